// The study's measuring phase: each controller's run, link by link (analysis/: step metrics as
// `blocksim metrics` prints them, peak torque, torque reversals), the tool's Cartesian position, and the
// tracking experiment.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/metrics_report.hpp"
#include "analysis/reversals.hpp"
#include "analysis/step_metrics.hpp"
#include "tuning/output.hpp"
#include "tuning/study/phases.hpp"
#include "util/number_format.hpp"

namespace blocksim::tuning {

namespace fs = std::filesystem;

void measure_links(StudyState& s, const StudyEntry& e) {
  const StudySpec& spec = s.spec;
  const StudyResults& res = s.res();
  EntryResult& r = s.entries[e.id];
  analysis::Report joint_report, torque_report;
  std::string chattering_csv = "column,reversals_per_s\n";
  for (int i = 1; i <= spec.links; ++i) {
    LinkResult l;
    const auto& pt = s.tables.get(s.run_file(e, expand(spec.position.file, i)));
    column_of(pt, expand(spec.position.column, i), spec.position.loc);
    column_of(pt, expand(spec.position.reference, i), spec.position.loc);
    analysis::ReportOptions po;
    po.columns = {expand(spec.position.column, i)};
    po.ref = expand(spec.position.reference, i);
    const analysis::Report rp = analysis::build_report(pt, po);
    const analysis::StepMetrics& m = *rp.rows.front().step;
    l.overshoot_pct = m.overshoot_pct, l.rise_time_s = m.rise_time, l.settling_time_s = m.settling_time;
    l.mse = m.mse, l.final_error = m.final_error;
    joint_report.rows.push_back(rp.rows.front());

    const auto& tt = s.tables.get(s.run_file(e, expand(spec.torque.file, i)));
    const std::string tcol = expand(spec.torque.column, i);
    const std::size_t tc = column_of(tt, tcol, spec.torque.loc);
    analysis::ReportOptions to;
    to.torque = {tcol};
    const analysis::Report rt = analysis::build_report(tt, to);
    l.peak_torque_nm = rt.rows.front().torque->peak_abs;
    torque_report.rows.push_back(rt.rows.front());
    l.chattering = analysis::reversals_per_s(tt.time(), tt.column(tc), spec.chattering_threshold);
    chattering_csv += tcol + "," + format_number(l.chattering) + "\n";

    const std::size_t k = static_cast<std::size_t>(i - 1);
    if (res.has_tau_limit) l.tau_limit_nm = spec.torque_limit[k];
    if (res.has_lower_bound) l.mse_lower_bound = res.lower_bounds[k].lower;
    if (s.open_loop) l.mse_open_loop_best = (*s.open_loop)[k];
    r.links.push_back(l);
  }
  write_file_atomic(s.run_file(e, "joint_metrics.csv"), analysis::format_report_csv(joint_report));
  write_file_atomic(s.run_file(e, "torque_metrics.csv"), analysis::format_report_csv(torque_report));
  write_file_atomic(s.run_file(e, "chattering.csv"), chattering_csv);
}

void measure_cartesian(StudyState& s, const StudyEntry& e) {
  if (!s.spec.cartesian) return;
  const StudyCartesian& c = *s.spec.cartesian;
  std::string file = s.run_file(e, c.file);
  if (!c.diagram.empty()) {
    const std::string cdir = (s.dir / "runs" / e.id / "cartesian").string();
    run_diagram(expand(c.diagram, 0, e.id), s.best_file(e), cdir, s.err);
    file = (fs::path(cdir) / c.file).string();
  }
  const auto& ct = s.tables.get(file);
  EntryResult& r = s.entries[e.id];
  for (std::size_t k = 0; k < c.columns.size(); ++k) {
    const auto yc = column_of(ct, c.columns[k], c.loc);
    const auto rc = column_of(ct, c.references[k], c.loc);
    const analysis::StepMetrics sm = analysis::step_metrics(ct.time(), ct.column(yc), ct.column(rc));
    r.cartesian.push_back(
        {c.columns[k], sm.overshoot_pct, sm.rise_time, sm.settling_time, sm.mse, sm.final_error});
  }
}

std::string tracking_dir(const StudyState& s, const StudyEntry& e) {
  return (s.dir / "runs" / e.id / "tracking").string();
}

void measure_tracking(StudyState& s, const StudyEntry& e) {
  if (!s.spec.tracking) return;
  const StudySpec& spec = s.spec;
  const std::string dir = tracking_dir(s, e);
  run_diagram(expand(spec.tracking->diagram, 0, e.id), s.best_file(e), dir, s.err);
  EntryResult& r = s.entries[e.id];
  r.tracking.clear();
  for (int i = 1; i <= spec.links; ++i) {
    TrackingLink l;
    const auto at = [&](const StudySignal& sig) -> const Table& {
      return s.tables.get((fs::path(dir) / expand(sig.file, i)).string());
    };
    const Table& et = at(spec.error);
    const std::size_t ec = column_of(et, expand(spec.error.column, i), spec.error.loc);
    double sum_sq = 0;
    for (const double v : et.column(ec)) {
      sum_sq += v * v;
      l.peak_error = std::max(l.peak_error, std::abs(v));
    }
    l.rms_error = std::sqrt(sum_sq / static_cast<double>(et.column(ec).size()));
    const Table& tt = at(spec.torque);
    const std::size_t tc = column_of(tt, expand(spec.torque.column, i), spec.torque.loc);
    for (const double v : tt.column(tc)) l.peak_torque_nm = std::max(l.peak_torque_nm, std::abs(v));
    if (s.res().has_tau_limit) l.tau_limit_nm = spec.torque_limit[static_cast<std::size_t>(i - 1)];
    r.tracking.push_back(l);
  }
}

void measure_all(StudyState& s) {
  for (const auto* e : s.controllers) {
    measure_links(s, *e);
    measure_cartesian(s, *e);
    measure_tracking(s, *e);
  }
  measure_margins(s);
  for (const auto* e : s.controllers) s.res().controllers.push_back(s.entries[e->id]);
  for (const auto* e : s.yardsticks) s.res().yardsticks.push_back(s.entries[e->id]);
}

}  // namespace blocksim::tuning
