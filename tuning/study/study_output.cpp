// The study's last phase: metrics.csv, report.md (study_report.hpp) and the summary.
#include <algorithm>
#include <cmath>
#include <ostream>

#include "tuning/output.hpp"
#include "tuning/study/phases.hpp"
#include "util/number_format.hpp"

namespace blocksim::tuning {

void write_outputs(StudyState& s, std::ostream& out) {
  StudyResults& res = s.res();
  write_file_atomic((s.dir / "metrics.csv").string(), metrics_csv(res));
  res.total_seconds = seconds_since(s.start);
  write_file_atomic((s.dir / "report.md").string(), study_report(res));
  for (const auto& w : s.oc.warnings) s.err << "warning: " << w << "\n";
  if (s.args.quiet) return;
  const bool swept = std::any_of(s.controllers.begin(), s.controllers.end(),
                                 [](const StudyEntry* e) { return !e->sweep.empty(); });
  out << metrics_csv(res) << "\ntuning: " << format_number(std::round(res.tune_seconds * 10) / 10)
      << " s, whole study: " << format_number(std::round(res.total_seconds * 10) / 10) << " s\n"
      << "wrote " << s.oc.out_dir << "/: metrics.csv, report.md, figures, tune/, runs/"
      << (swept ? ", robust/" : "") << "\n";
}

}  // namespace blocksim::tuning
