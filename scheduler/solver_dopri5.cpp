// Dormand–Prince 5(4), adaptive (Hairer, Nørsett & Wanner, coefficients of DOPRI5): steps land on
// breakpoints, sample hits and log times.
#include <algorithm>
#include <cmath>

#include "scheduler/engine.hpp"
#include "scheduler/solver.hpp"
#include "util/number_format.hpp"

namespace blocksim {

void run_dopri5(Engine& e) {
  const SolverSpec& s = e.spec();
  const double tol = e.tol();
  const int nx = e.nx();
  auto& w = e.work();
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15,
                          a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                          a54 = -212.0 / 729, a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                          a64 = 49.0 / 176, a65 = -5103.0 / 18656, a71 = 35.0 / 384, a73 = 500.0 / 1113,
                          a74 = 125.0 / 192, a75 = -2187.0 / 6784, a76 = 11.0 / 84;
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                          e6 = 22.0 / 525, e7 = -1.0 / 40;
  double* x = e.x();
  double *k1 = w[0].data(), *k2 = w[1].data(), *k3 = w[2].data(), *k4 = w[3].data(), *k5 = w[4].data(),
         *k6 = w[5].data(), *k7 = w[6].data(), *xt = w[7].data(), *x0 = w[8].data(), *x5 = w[9].data();
  double h = s.dt > 0 ? s.dt : 1e-3;
  if (s.max_step > 0) h = std::min(h, s.max_step);
  while (e.t() < s.t_end - tol) {
    double stop = std::min(e.next_hit_after(e.t()), e.next_log_time());
    stop = std::min(stop, s.t_end);
    if (nx == 0) {
      ++e.result().steps;
      if (!e.major(stop)) return;
      continue;
    }
    std::copy(x, x + nx, x0);
    const double t0 = e.t();
    e.eval(t0, x0, k1, false);
    for (;;) {
      if (s.max_step > 0) h = std::min(h, s.max_step);
      bool land = false;
      double hs = h;
      if (t0 + h >= stop - tol) hs = stop - t0, land = true;
      for (int i = 0; i < nx; ++i) xt[i] = x0[i] + hs * a21 * k1[i];
      e.eval(t0 + c2 * hs, xt, k2, true);
      for (int i = 0; i < nx; ++i) xt[i] = x0[i] + hs * (a31 * k1[i] + a32 * k2[i]);
      e.eval(t0 + c3 * hs, xt, k3, true);
      for (int i = 0; i < nx; ++i) xt[i] = x0[i] + hs * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
      e.eval(t0 + c4 * hs, xt, k4, true);
      for (int i = 0; i < nx; ++i)
        xt[i] = x0[i] + hs * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
      e.eval(t0 + c5 * hs, xt, k5, true);
      for (int i = 0; i < nx; ++i)
        xt[i] = x0[i] + hs * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
      e.eval(t0 + hs, xt, k6, true);
      for (int i = 0; i < nx; ++i)
        x5[i] = x0[i] + hs * (a71 * k1[i] + a73 * k3[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
      e.eval(t0 + hs, x5, k7, true);
      double err = 0;
      for (int i = 0; i < nx; ++i) {
        const double ei = hs * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
        const double sc = s.atol + s.rtol * std::max(std::abs(x0[i]), std::abs(x5[i]));
        err += (ei / sc) * (ei / sc);
      }
      err = std::sqrt(err / nx);
      if (!std::isfinite(err)) {
        std::copy(x5, x5 + nx, x);
        e.fail_nonfinite(t0 + hs);
        return;
      }
      if (err <= 1.0) {
        std::copy(x5, x5 + nx, x);
        const double factor = std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);
        if (!land)
          h = hs * factor;
        else
          h = std::max(h, hs * factor);  // a shortened landing step says little about the next one
        e.constrain();
        ++e.result().steps;
        if (!e.major(land ? stop : t0 + hs)) return;
        break;
      }
      ++e.result().rejected;
      h = hs * std::max(0.2, 0.9 * std::pow(err, -0.2));
      if (h < 1e-14 * std::max(1.0, std::abs(t0))) {
        e.fail("step size underflow at t=" + format_number(t0) +
                   ": the system is too stiff or discontinuous for dopri5",
               "");
        return;
      }
    }
  }
}

}  // namespace blocksim
