#pragma once
// The frequency domain of a linear model (design/linear_model.hpp): its response at s = jw (continuous) or
// z = e^{jwT} (sampled), Bode data, gain and phase margins, poles and zeros. Eigen only.
#include <complex>
#include <vector>

#include "design/linear_model.hpp"

namespace blocksim::design {

// G(jw) = C (jw I - A)^-1 B + D of input `in` to output `out` (e^{jwT} for a sampled model).
std::complex<double> response(const LinearModel& m, double w, int out = 0, int in = 0);

struct BodeData {
  std::vector<double> w, magnitude_db, phase_deg;  // phase unwrapped along w, from atan2 at the first
};
// `points` log-spaced frequencies from w_min to w_max (rad/s), of input `in` to output `out`.
BodeData bode(const LinearModel& m, double w_min, double w_max, int points, int out = 0, int in = 0);

struct Margins {
  double gain_margin = 0;      // 1 / |L| at the phase crossover (infinity: the phase never crosses -180)
  double gain_margin_db = 0;
  double phase_crossover = 0;  // rad/s (NaN: none)
  double phase_margin = 0;     // deg, 180 + arg L at the gain crossover (infinity: |L| never crosses 1)
  double gain_crossover = 0;   // rad/s (NaN: none)
  double delay_margin = 0;     // s: phase margin / gain crossover (infinity: no crossover)
  // The smallest gain margin above 0 dB, and where: how far the gain may rise. A conditionally stable loop
  // (integral action on an inertia: arg L -> -270 deg as w -> 0) also crosses -180 deg far below its
  // bandwidth with |L| >> 1, a gain margin of many negative dB that `gain_margin` may report.
  double upper_gain_margin_db = 0;  // infinity: none
  double upper_phase_crossover = 0;  // rad/s (NaN: none)
};
// Of the loop L closed as L / (1 + L), searched over [w_min, w_max]: each margin is the smallest of its
// crossovers (MATLAB's `margin`), every crossover located by bisection to 1e-15 relative in w.
Margins margins(const LinearModel& m, double w_min, double w_max);
// A frequency range that covers the model's dynamics: three decades either side of its poles' and zeros'
// magnitudes (for a sampled model, from there up to the Nyquist frequency pi / T).
void default_range(const LinearModel& m, double& w_min, double& w_max);

std::vector<std::complex<double>> poles(const LinearModel& m);
// Transmission zeros of a model with one input and one output: the finite eigenvalues of the pencil
// ([A B; C D], [I 0; 0 0]).
std::vector<std::complex<double>> zeros(const LinearModel& m);

}  // namespace blocksim::design
