// blocksim trim: a pendulum held at an angle by the torque it finds, against (g/l) sin(theta); the point
// written, read back by linearize --op, gives the closed-form eigenvalues there.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "design/frequency.hpp"
#include "design/trim.hpp"
#include "tests/design/design_helpers.hpp"
#include "tests/support/run_blocksim.hpp"

namespace blocksim::testing {
namespace {

const char* kPendulum = R"(name: pendulum
solver: {method: dopri5, t_end: 1}
parameters: {g: 9.81, l: 0.7}
blocks:
  - {name: torque, type: constant, params: {value: 0}}
  - {name: accel, type: function, params: {expr: "-$g / $l * sin(u0) + u1"}}
  - {name: in, type: mux, params: {inputs: 2}}
  - {name: omega, type: integrator, params: {x0: 0.3}}
  - {name: theta, type: integrator, params: {x0: 0.1}}
connections:
  - theta -> in.u1
  - torque -> in.u2
  - in -> accel
  - accel -> omega
  - omega -> theta
)";

TEST(Trim, FindsTheHoldingTorqueOfAPendulum) {
  TempDir dir;
  const std::string path = write_diagram(dir, "pendulum.yaml", kPendulum);
  const double g = 9.81, l = 0.7, theta = 0.9;
  design::TrimOptions o;
  o.fix = {"theta.y=0.9"}, o.free = {"torque.y"};
  const auto r = design::trim(Diagram::load(path), o);
  ASSERT_EQ(r.op.states.size(), 2u);
  EXPECT_EQ(r.op.states[0].first, "omega");
  EXPECT_NEAR(r.op.states[0].second[0], 0, 1e-10);
  EXPECT_NEAR(r.op.states[1].second[0], theta, 1e-10);
  ASSERT_EQ(r.op.signals.size(), 1u);
  EXPECT_EQ(r.op.signals[0].first, "torque.y");
  EXPECT_NEAR(r.op.signals[0].second[0], g / l * std::sin(theta), 1e-9);
  // Linearised there (the torque held at its value, the angle's input the torque): theta'' = -(g/l) cos(theta) theta.
  const std::string op = dir.path() + "/op.yaml";
  std::ofstream(op) << design::to_yaml(r.op);
  design::LinearizeOptions lo;
  lo.in = {"torque.y"}, lo.out = {"theta.y"}, lo.op_file = op;
  const auto m = linearize_file(path, lo);
  const auto p = design::poles(m);
  ASSERT_EQ(p.size(), 2u);
  const double w = std::sqrt(g / l * std::cos(theta));
  for (const auto& s : p) EXPECT_NEAR(std::abs(s.imag()), w, 1e-6) << s;
  // The same through the program.
  const auto cli = run_blocksim({"trim", path, "--fix", "theta.y=0.9", "--free", "torque.y", "-o", dir.path() + "/op2.yaml"});
  EXPECT_EQ(cli.status, 0) << cli.err;
  EXPECT_NE(cli.err.find("trimmed in"), std::string::npos) << cli.err;
}

TEST(Trim, SaysWhichResidualIsLeftWhenItCannotConverge) {
  TempDir dir;
  const std::string path = write_diagram(dir, "pendulum.yaml", kPendulum);
  const auto r = run_blocksim({"trim", path, "--fix", "theta.y=2"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("trim did not converge"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the output theta.y minus its --fix value"), std::string::npos) << r.err;
}


// A sampled system's fixed point z = A z + B u: z = (I - A)^-1 B u.
TEST(Trim, FindsTheFixedPointOfASampledSystem) {
  TempDir dir;
  const std::string path = write_diagram(dir, "dss.yaml", R"(name: dss
solver: {method: euler, t_end: 1, dt: 0.02}
blocks:
  - {name: u, type: constant, params: {value: 0.5}}
  - {name: sys, type: discrete_state_space, params: {A: [[0.9, 0.2], [-0.1, 0.7]], B: [[1], [0.5]], C: [[1, -1]]}, sample_time: 0.02}
  - {name: sink, type: terminator}
connections:
  - u -> sys
  - sys -> sink
)");
  const auto r = design::trim(Diagram::load(path), {});
  Eigen::Matrix2d A;
  A << 0.9, 0.2, -0.1, 0.7;
  const Eigen::Matrix2d IA = Eigen::Matrix2d::Identity() - A;
  const Eigen::Vector2d z = IA.partialPivLu().solve(Eigen::Vector2d(1, 0.5) * 0.5);
  ASSERT_EQ(r.op.states.size(), 1u);
  ASSERT_GE(r.op.states[0].second.size(), 2u);
  EXPECT_NEAR(r.op.states[0].second[0], z[0], 1e-9);
  EXPECT_NEAR(r.op.states[0].second[1], z[1], 1e-9);
}

}  // namespace
}  // namespace blocksim::testing
