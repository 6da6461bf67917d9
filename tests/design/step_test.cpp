// blocksim step: the linear model's step response beside the diagram's own. For a linear diagram the two
// are the same response (and the closed form); for a pendulum at rest they agree for a small step, and part
// by the square of a large one.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "design/step.hpp"
#include "tests/design/design_helpers.hpp"
#include "tests/support/run_blocksim.hpp"

namespace blocksim::testing {
namespace {

design::StepData step_of(const std::string& path, double amplitude, double t_end) {
  auto d = Diagram::load(path, {});
  design::LinearizeOptions o;
  o.in = {"torque.y"}, o.out = {"theta.y"};
  design::DiagramFunction f(d, o, d->solver());
  const auto m = f.linearize(f.x0(), Eigen::VectorXd::Zero(f.nu()), false);
  return design::step_response(f, m, amplitude, t_end, 401);
}

// theta'' = -c theta' - k theta + torque: a linear "pendulum" whose step response has a closed form.
// With c = 2 zeta w, k = w^2 and zeta < 1: theta = A/k (1 - e^{-zeta w t} (cos wd t + zeta w / wd sin wd t)).
TEST(Step, LinearDiagramCoincidesWithItsModelAndTheClosedForm) {
  TempDir dir;
  const std::string path = write_diagram(dir, "lin.yaml", R"(name: lin
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: torque, type: constant, params: {value: 0}}
  - {name: accel, type: transfer_fcn, params: {num: [1], den: [1, 0.8, 4]}}
  - {name: theta, type: gain, params: {k: 1}}
  - {name: sink, type: terminator}
connections:
  - torque -> accel
  - accel -> theta
  - theta -> sink
)");
  const double A = 0.3, w = 2, zeta = 0.2, wd = w * std::sqrt(1 - zeta * zeta);
  const auto d = step_of(path, A, 8);
  ASSERT_EQ(d.t.size(), 401u);
  double worst = 0, worst_closed = 0;
  for (size_t k = 0; k < d.t.size(); ++k) {
    const double t = d.t[k];
    const double want = A / (w * w) * (1 - std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t)));
    worst = std::max(worst, std::abs(d.linear[0][k] - d.nonlinear[0][k]));
    worst_closed = std::max(worst_closed, std::abs(d.linear[0][k] - want));
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(worst_closed, 1e-12);
}

std::string pendulum(const TempDir& dir) {
  return write_diagram(dir, "pendulum.yaml", R"(name: pendulum
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: torque, type: constant, params: {value: 0}}
  - {name: accel, type: function, params: {expr: "-9.81 / 0.7 * sin(u0) - 0.5 * u2 + u1"}}
  - {name: in, type: mux, params: {inputs: 3}}
  - {name: omega, type: integrator, params: {x0: 0}}
  - {name: theta, type: integrator, params: {x0: 0}}
connections:
  - theta -> in.u1
  - torque -> in.u2
  - omega -> in.u3
  - in -> accel
  - accel -> omega
  - omega -> theta
)");
}

// Near its stable equilibrium a pendulum is its linear model: the gap is of the second order in the step
// (sin's cubic term: of the third), so a step 100 times larger parts the two by far more than 100 times.
TEST(Step, PendulumAgreesWithItsModelForASmallStep) {
  TempDir dir;
  const std::string path = pendulum(dir);
  const auto gap = [&](double A) {
    const auto d = step_of(path, A, 5);
    double g = 0, peak = 0;
    for (size_t k = 0; k < d.t.size(); ++k) {
      g = std::max(g, std::abs(d.linear[0][k] - d.nonlinear[0][k]));
      peak = std::max(peak, std::abs(d.linear[0][k]));
    }
    return g / peak;
  };
  const double small = gap(0.01), large = gap(10.0);
  EXPECT_LT(small, 1e-5) << small;
  EXPECT_GT(large, 1e-2) << large;
}

TEST(Step, WritesTheTableAndThePicture) {
  TempDir dir;
  const std::string png = dir.path() + "/step.png";
  const auto r = run_blocksim({"step", pendulum(dir), "--in", "torque.y", "--out", "theta.y", "--amplitude", "0.1",
                               "--t-end", "3", "-o", png});
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream csv(dir.path() + "/step.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,theta.y linear,theta.y nonlinear");
  EXPECT_TRUE(std::ifstream(png).good());
  const auto bad = run_blocksim({"step", pendulum(dir), "--in", "torque.y", "--out", "theta.y", "--t-end", "0"});
  EXPECT_EQ(bad.status, 2) << bad.err;
}

}  // namespace
}  // namespace blocksim::testing
