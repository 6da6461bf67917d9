// The fixed-step solvers: forward Euler and classical Runge–Kutta 4 on the dt grid (shortened to land on
// breakpoints and sample hits).
#include <algorithm>

#include "scheduler/engine.hpp"
#include "scheduler/solver.hpp"

namespace blocksim {

namespace {

// One step of h from (t0, x): x advanced in place.
void euler_step(Engine& e, double t0, double h, double* x) {
  const int nx = e.nx();
  double* k1 = e.work()[0].data();
  e.eval(t0, x, k1, false);
  for (int i = 0; i < nx; ++i) x[i] += h * k1[i];
}

// x is the context's own state vector (Engine::x()): each stage's state is written straight into it, where
// the evaluation reads it, and each stage's derivatives are used where the evaluation left them, summed as
// they come: sum = k1, + 2 k2, + 2 k3, then + k4, the additions of k1 + 2 k2 + 2 k3 + k4 in their order.
void rk4_step(Engine& e, double t0, double h, double* x) {
  const int nx = e.nx();
  auto& w = e.work();
  double *sum = w[0].data(), *x0 = w[5].data();
  const double* k = e.eval_here(t0, false);
  std::copy(x, x + nx, x0);
  for (int i = 0; i < nx; ++i) sum[i] = k[i], x[i] = x0[i] + 0.5 * h * k[i];
  k = e.eval_here(t0 + 0.5 * h, true);
  for (int i = 0; i < nx; ++i) sum[i] += 2 * k[i], x[i] = x0[i] + 0.5 * h * k[i];
  k = e.eval_here(t0 + 0.5 * h, true);
  for (int i = 0; i < nx; ++i) sum[i] += 2 * k[i], x[i] = x0[i] + h * k[i];
  k = e.eval_here(t0 + h, true);
  for (int i = 0; i < nx; ++i) x[i] = x0[i] + h / 6.0 * (sum[i] + k[i]);
}

// The grid loop both share: step k lands on k·dt unless a breakpoint or a sample hit comes first.
template <void (*Step)(Engine&, double, double, double*)>
void run_fixed(Engine& e) {
  const SolverSpec& s = e.spec();
  const double tol = e.tol();
  const int nx = e.nx();
  double* x = e.x();
  const Engine::Grid steps(s.dt);  // its 1 / dt once, not at every step
  long long k = 0;
  while (e.t() < s.t_end - tol) {
    const double grid = std::min(steps.at(k + 1), s.t_end);
    const double t_next = std::min(grid, e.next_hit_after(e.t()));
    const double h = t_next - e.t(), t0 = e.t();
    if (nx > 0) {
      Step(e, t0, h, x);
      e.constrain();
    }
    if (t_next >= grid - tol) ++k;
    ++e.result().steps;
    if (!e.major(t_next >= grid - tol ? grid : t_next)) return;
  }
}

}  // namespace

void run_euler(Engine& engine) {
  run_fixed<euler_step>(engine);
}
void run_rk4(Engine& engine) {
  run_fixed<rk4_step>(engine);
}

}  // namespace blocksim
