// The Jacobian J = d f / d x of the derivative function (Engine::eval), from the blocks' own partials by the
// chain rule (scheduler/chain_rule.hpp) through the stage order, without injections or taps.
#include <algorithm>

#include "scheduler/engine.hpp"

namespace blocksim {

bool Engine::set_up_jacobian(std::string& why) {
  if (s_.jacobian == "dq") {
    why = "solver.jacobian: dq";
    return false;
  }
  return jac_.set_up(c_, stage_order_, {}, why);
}

void Engine::jacobian(double t, const double* x, double* J) {
  const auto nx = static_cast<size_t>(c_.solver_states());
  double* cx = c_.x().data();
  if (x != cx) std::copy(x, x + nx, cx);
  run_outputs(run_stage_, t);
  jac_.compute(c_, t, t_);
  std::fill(J, J + nx * nx, 0.0);
  for (size_t r = 0; r < nx; ++r) {
    size_t lo = 0, hi = 0;
    const double* row = jac_.xdot_row(r, lo, hi);
    for (size_t c = lo; c < hi; ++c) J[c * nx + r] = row[c];
  }
}

}  // namespace blocksim
