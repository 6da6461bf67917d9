#pragma once
// `blocksim study STUDY.yaml`: the whole experiment of a study file (tuning/study_spec.hpp) through the
// libraries, without spawning the blocksim program: tune every controller and yardstick (tuner.hpp), run the
// tuned diagrams (scope CSV in runs/<id>/), sweep them (sweep.hpp, robust/<id>/), measure every link
// (analysis/: step metrics, peak torque, torque reversals), bound the MSE from below (physical_limit.hpp),
// draw the figures (gnuplot, Graphviz) and write metrics.csv and report.md (study_report.hpp). Each of those
// is a phase of tuning/study/phases.hpp over one StudyState (tuning/study/state.hpp); run_study calls them in
// order.
#include <iosfwd>
#include <string>
#include <vector>

#include "tuning/study_report.hpp"
#include "tuning/study_spec.hpp"

namespace blocksim::tuning {

struct StudyArgs {
  std::string study;
  std::string out;  // "" = out/<study>/
  bool quick = false;
  unsigned threads = 0;           // 0 = all cores
  std::vector<std::string> only;  // ids of the controllers and yardsticks to include; empty = all
  bool terminal = false;          // progress bars on stderr
  bool quiet = false;             // no progress and no summary
  bool figures = true;            // draw figures (gnuplot, dot)
};

struct StudyOutcome {
  std::string out_dir;
  StudyResults results;
  std::vector<std::string> warnings;  // figures skipped and why
};

// Throws InputError for a bad study (or a bad tune/sweep spec or diagram it names), std::runtime_error when a
// tuned run fails or files cannot be written. The summary goes to `out`, progress and warnings to `err`.
StudyOutcome run_study(const StudyArgs& args, std::ostream& out, std::ostream& err);

// A reference table (controller,link,<metrics.csv columns>): (controller, link) -> column -> value. Throws
// InputError at FILE:LINE:COL for a malformed file.
std::map<std::pair<std::string, int>, std::map<std::string, double>> read_reference_csv(
    const std::string& path);

}  // namespace blocksim::tuning
