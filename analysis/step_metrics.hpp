#pragma once
// Step-response and tracking-error metrics of one response y(t) against its reference r(t), over in-memory
// samples (the tuner calls this without files; the metrics command calls it per CSV column). No allocation.
//
// Conventions (MATLAB `stepinfo(y, t, yfinal, yinit)`, with yfinal = the final reference):
// - The step starts at the first sample where r differs from r(t0) (t0 for a constant reference), and goes
// from
//   y just before that sample (y(t0) for a step at t0) to r(t_end). Negative steps are measured in their own
//   direction. Rise and settling times count from the step time; samples before the step are not searched.
// - Overshoot: 100 * (furthest excursion past r(t_end) in the step's direction) / |step|, 0 if none.
// - Rise time: first 10 % crossing to first 90 % crossing of the step, linearly interpolated; NaN if the
//   response never reaches 90 %.
// - Settling time: the time after which |y − r(t_end)| stays within band·|step|, interpolated at the last
// exit;
//   NaN when the last sample is still outside (the data cannot show it settling).
// - With a zero step (y already at the reference) the three step figures are NaN; the error figures stand.
// - Errors use e = r(t) − y(t) sample by sample: steady-state error = mean |e| over the samples in the last
//   10 % of the horizon; final error = |e(t_end)|; MSE = mean e² over all samples (the paper's eq. 50);
//   IAE = ∫|e|, ISE = ∫e², ITAE = ∫(t − t_step)|e| over t ≥ t_step, all trapezoidal over the samples.
#include <span>

namespace blocksim::analysis {

struct StepOptions {
  double band = 0.02;     // settling band as a fraction of |step|, in (0, 1)
  double rise_low = 0.1;  // rise-time limits as fractions of the step, 0 <= low < high <= 1
  double rise_high = 0.9;
  double steady_state_window =
      0.1;  // fraction of the horizon, at its end, averaged for the steady-state error
};

struct StepMetrics {
  double step_time = 0;        // s
  double initial_value = 0;    // y just before the step
  double final_reference = 0;  // r(t_end)
  double overshoot_pct = 0;
  double rise_time = 0;      // s, NaN: never reached the upper rise limit
  double settling_time = 0;  // s from the step, NaN: not settled by t_end
  double steady_state_error = 0;
  double final_error = 0;
  double mse = 0;
  double iae = 0;
  double ise = 0;
  double itae = 0;
};

// t, y and ref have the same length >= 2 and t does not decrease; throws std::invalid_argument otherwise or
// when the options are out of range.
StepMetrics step_metrics(std::span<const double> t, std::span<const double> y, std::span<const double> ref,
                         const StepOptions& options = {});
// A constant reference (the step then starts at t0).
StepMetrics step_metrics(std::span<const double> t, std::span<const double> y, double ref,
                         const StepOptions& options = {});

// Mean of (ref − y)² over the samples: the paper's objective, without the rest.
double mean_square_error(std::span<const double> y, std::span<const double> ref);

}  // namespace blocksim::analysis
