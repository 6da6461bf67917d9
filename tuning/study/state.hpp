#pragma once
// What the phases of a study (tuning/study/phases.hpp) hand on to each other: the spec and the arguments, the
// output folder, the entries --only keeps, each entry's results as they fill in, the open-loop MSE, the scope
// files read so far, and the outcome being built. run_study (tuning/study_run.cpp) makes one and passes it
// through the phases in order; a test can make one by hand and run one phase on it.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tuning/study_report.hpp"
#include "tuning/study_run.hpp"
#include "tuning/study_spec.hpp"
#include "util/csv_table.hpp"

namespace blocksim::tuning {

using StudyClock = std::chrono::steady_clock;

double seconds_since(StudyClock::time_point start);

// The scope files of the runs, each read once.
class Tables {
 public:
  const Table& get(const std::string& path);

 private:
  std::map<std::string, Table> cache_;
};

// A column of a table, with an error at the study's signal when it is missing (and "did you mean").
std::size_t column_of(const Table& t, const std::string& name, const SourceLoc& where);

struct StudyState {
  // `start` is when the study began (before its file was loaded): the report's wall times count from it.
  StudyState(StudyArgs args, StudySpec spec, std::ostream& err,
             StudyClock::time_point start = StudyClock::now());
  StudyState(const StudyState&) = delete;  // controllers and yardsticks point into spec
  StudyState& operator=(const StudyState&) = delete;

  const StudyArgs args;
  const StudySpec spec;
  std::ostream& err;  // progress, diagram warnings
  const StudyClock::time_point start;

  StudyOutcome oc;            // out_dir, results (what the report publishes), warnings
  std::filesystem::path dir;  // oc.out_dir
  std::vector<const StudyEntry*> controllers, yardsticks;  // those --only keeps, in the spec's order
  std::map<std::string, EntryResult> entries;              // by id: tuning, sweep, links, Cartesian
  std::optional<std::vector<double>> open_loop;            // per link: the open-loop yardstick's MSE
  Tables tables;

  StudyResults& res() { return oc.results; }
  // A file of the entry's run: DIR/runs/ID/FILE.
  std::string run_file(const StudyEntry& e, const std::string& file) const;
  // The entry's tuned parameters: DIR/tune/ID/best.yaml.
  std::string best_file(const StudyEntry& e) const;
};

}  // namespace blocksim::tuning
