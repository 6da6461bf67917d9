// `blocksim study`: the phases of tuning/study/phases.hpp in order, over one StudyState.
#include "tuning/study_run.hpp"

#include <utility>

#include "tuning/study/phases.hpp"

namespace blocksim::tuning {

StudyOutcome run_study(const StudyArgs& a, std::ostream& out, std::ostream& err) {
  const auto start = StudyClock::now();
  StudyState s(a, load_study(a.study), err, start);
  open_study(s);    // the output folder, the entries --only keeps, the reference table
  tune_and_run(s);  // tune/<id>/, runs/<id>/
  sweep_all(s);     // robust/<id>/
  bound_open_loop(s);
  bound_lower(s);
  measure_all(s);  // runs/<id>/*_metrics.csv, chattering.csv
  if (a.figures) draw_figures(s);
  write_outputs(s, out);  // metrics.csv, report.md, the summary
  return std::move(s.oc);
}

}  // namespace blocksim::tuning
