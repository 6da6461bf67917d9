#pragma once
// What `blocksim inspect PATH…` looks at. A PATH is a scope log (CSV whose first column is t, .h5 or .mat),
// a run folder, or a study's output folder; folders are searched to any depth. Each scope belongs to a run:
// the folder it is in, named by its path below the PATH (with the PATH's own name in front when several PATHs
// are given). A folder with metrics.csv is a study; any folder with best.yaml or convergence.csv is a tuning.
#include <string>
#include <vector>

namespace blocksim::inspect {

struct ScopeSource {
  std::string run;    // "runs/pid"
  std::string scope;  // the file's name without its extension: "joints"
  std::string path;   // as found (relative to the working folder when the PATH was)
};

struct TuningSource {
  std::string name;             // its folder below the PATH: "tune/pid"
  std::string best_yaml;        // "" when there is none
  std::string convergence_csv;  // "" when there is none
};

struct Sources {
  std::vector<ScopeSource> scopes;
  std::vector<std::string> metrics;  // each study's metrics.csv
  std::vector<TuningSource> tunings;
};

// Every problem (a PATH that does not exist, nothing to show in it) is an InputError at that PATH.
Sources discover(const std::vector<std::string>& paths);

// Whether a file is a scope log: .h5 or .mat (also with a trailing .partial), or a CSV whose first header
// cell, without its unit, is t.
bool is_scope_log(const std::string& path);

}  // namespace blocksim::inspect
