#pragma once
// What `blocksim study` publishes, from results already in memory: metrics.csv and report.md. Pure text
// generation (no files, no runs), so every number of the report is tested here; tuning/study_run.cpp measures
// and fills StudyResults.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace blocksim::tuning {

// One controller on one link (the metrics.csv row). Step figures follow analysis/step_metrics.hpp (NaN: never
// rose / never settled); chattering is analysis::reversals_per_s of the torque.
struct LinkResult {
  double overshoot_pct = 0, rise_time_s = 0, settling_time_s = 0, mse = 0, final_error = 0;
  double peak_torque_nm = 0, chattering = 0;
  std::optional<double> tau_limit_nm, mse_lower_bound, mse_open_loop_best;
};

struct TunedParameter {
  std::string name;
  double value = 0, lower = 0, upper = 0;
  bool log_scale = false;
};

struct TuneSummary {
  std::vector<TunedParameter> parameters;
  std::string objective;  // the objective in words ("1 × mse(joints: q1, q2, q3)")
  double best = 0;
  std::size_t evaluations = 0, failures = 0, iterations = 0;
  double seconds = 0;
};

struct SweepRow {
  std::vector<double> axes;
  std::map<std::string, double> terms;
  std::string status;  // ok, undefined, failed
};
struct SweepTable {
  std::vector<std::string> axes, terms;
  std::vector<SweepRow> rows;
};

struct AxisResult {  // a Cartesian coordinate of the tool
  std::string axis;
  double overshoot_pct = 0, rise_time_s = 0, settling_time_s = 0, mse = 0, final_error = 0;
};

struct TrackingLink {  // a controller following the smooth reference, on one link
  double rms_error = 0, peak_error = 0, peak_torque_nm = 0;
  std::optional<double> tau_limit_nm;
};

struct LoopMargins {  // one joint's loop about one pose (design::Margins)
  std::string pose;
  int link = 0;
  double gain_margin_db = 0, phase_crossover = 0, phase_margin_deg = 0, gain_crossover = 0, delay_margin_s = 0;
  double closed_loop_radius = 0;  // the largest |z| of the closed loop's poles (< 1: stable)
};

struct EntryResult {
  std::string name, id;
  std::vector<LinkResult> links;  // controllers only; one per link
  TuneSummary tune;
  std::optional<SweepTable> sweep;
  std::vector<AxisResult> cartesian;
  std::vector<TrackingLink> tracking;  // one per link, when the study has a tracking experiment
  std::vector<LoopMargins> margins;    // per pose and link, for the controllers the margins section names
};

struct LinkBound {
  double lower = 0, primal = 0;
  double a_max = 0;  // the relaxation's acceleration (rad/s^2)
  double box_q_lo = 0, box_q_hi = 0, box_qd_max = 0;
  // What the study's runs (every controller's and yardstick's) did on this joint: the bound covers them only
  // if they stay inside the box. The rate is the largest |q_{k+1} - q_k| / (t_{k+1} - t_k) of the logged
  // angles.
  double run_q_min = 0, run_q_max = 0, run_rate_max = 0;
  bool runs_inside() const {
    return run_q_min >= box_q_lo && run_q_max <= box_q_hi && run_rate_max <= box_qd_max;
  }
};

struct StudyResults {
  std::string title, setup;
  std::map<std::string, std::string> notes;  // section -> Markdown (StudySpec::notes)
  bool quick = false;
  int links = 0;
  std::vector<EntryResult> controllers, yardsticks;
  // (controller name, link) -> metrics.csv column -> value; the reference's own rows.
  std::map<std::pair<std::string, int>, std::map<std::string, double>> reference;
  bool has_reference = false;
  std::string reference_label = "reference";
  std::vector<std::string> reference_tables;  // per link, or empty
  bool has_tau_limit = false, has_lower_bound = false, has_open_loop = false;
  std::vector<LinkBound> lower_bounds;  // per link when has_lower_bound
  std::string open_loop_name;
  double chattering_threshold = 1.0;
  std::vector<std::string> robustness_terms;                       // empty: every term of the first sweep
  std::map<std::string, std::string> robustness_labels;            // axis / term name -> heading
  std::vector<std::string> figures;                                // pictures, one per row, in order
  std::vector<std::pair<std::string, std::string>> diagram_links;  // file, caption
  std::vector<std::string> tracking_figures;                       // in the tracking section
  std::vector<std::string> margins_figures;                        // in the margins section
  std::string margins_loop, margins_assumptions;                   // the opening, the study's `set`
  double tune_seconds = 0, total_seconds = 0;
};

// The metrics.csv columns: the paper's nine, with tau_limit_nm, mse_lower_bound and mse_open_loop_best where
// the study has them.
std::vector<std::string> metrics_columns(const StudyResults& r);
std::string metrics_csv(const StudyResults& r);

// -1 when `value` lies within 1 % of the range from `lower`, +1 within 1 % from `upper`, else 0; a log-scale
// tunable measures the distance in log(value). Exactly 1 % counts as on the bound.
int bound_flag(const TunedParameter& p, double fraction = 0.01);

// The report's ✓: ours is at least as good as the reference (smaller is better). An undefined (NaN) value of
// ours is never as good; an undefined or missing reference value is beaten by any defined one of ours.
bool at_least_as_good(double ours, std::optional<double> reference);

// "%.4g", or "never" for NaN (rise or settling that did not happen).
std::string fmt4(double v);

std::string study_report(const StudyResults& r);

}  // namespace blocksim::tuning
