#include "design/step.hpp"

#include <cmath>

#include "design/sampling.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::design {

StepData step_response(DiagramFunction& f, const LinearModel& m, double amplitude, double t_end, int points, int substeps) {
  const SourceLoc cli{"<command line>", 0, 0};
  if (f.hybrid())
    throw InputError(cli, "step of a sampled loop (continuous and sampled states) is not supported: its diagram between "
                          "hits is no function f(x, u) to integrate; compare with `blocksim run` instead");
  if (!(t_end > 0)) throw InputError(cli, "--t-end must be > 0, got " + format_number(t_end));
  if (m.A.rows() != f.nx())
    throw InputError(cli, "step needs every state in the model (the sampled blocks' inert states were left out)");
  const bool sampled = m.sample_time > 0;
  const double dt = sampled ? m.sample_time : t_end / (points - 1);
  const long n = sampled ? static_cast<long>(std::floor(t_end / dt + 1e-9)) + 1 : points;
  const long nx = f.nx(), ny = f.ny();
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(f.nu(), amplitude), zero = Eigen::VectorXd::Zero(f.nu());
  Eigen::MatrixXd Phi = m.A, Gamma = m.B;
  if (!sampled) zero_order_hold(m.A, m.B, dt, Phi, Gamma);
  const Eigen::VectorXd x0 = f.x0();
  Eigen::VectorXd fx, y0, y, k1, k2, k3, k4;
  f.eval(x0, zero, fx, y0);
  StepData d;
  d.linear.assign(static_cast<size_t>(ny), {});
  d.nonlinear.assign(static_cast<size_t>(ny), {});
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(nx), x = x0;
  const double h = dt / substeps;
  for (long k = 0; k < n; ++k) {
    d.t.push_back(static_cast<double>(k) * dt);
    const Eigen::VectorXd yl = m.C * dx + m.D * u;
    f.eval(x, u, fx, y);
    for (long r = 0; r < ny; ++r) {
      d.linear[static_cast<size_t>(r)].push_back(yl[r]);
      d.nonlinear[static_cast<size_t>(r)].push_back(y[r] - y0[r]);
    }
    dx = Phi * dx + Gamma * u;
    if (sampled) {
      x = fx;  // x[k+1]
      continue;
    }
    for (int s = 0; s < substeps; ++s) {
      f.eval(x, u, k1, y);
      f.eval(x + h / 2 * k1, u, k2, y);
      f.eval(x + h / 2 * k2, u, k3, y);
      f.eval(x + h * k3, u, k4, y);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return d;
}

}  // namespace blocksim::design
