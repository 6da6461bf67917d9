// blocksim linearize against closed forms: a state_space block's own matrices, a transfer function's
// response and poles, a mass-spring-damper's characteristic roots, a pendulum's two equilibria.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

#include "design/frequency.hpp"
#include "tests/design/design_helpers.hpp"

namespace blocksim::testing {
namespace {

using design::LinearizeOptions;

std::string matrix_yaml(const Eigen::MatrixXd& m) {
  std::string s = "[";
  for (long r = 0; r < m.rows(); ++r) {
    s += r ? ", [" : "[";
    for (long c = 0; c < m.cols(); ++c) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", m(r, c));
      s += (c ? ", " : "") + std::string(buf);
    }
    s += "]";
  }
  return s + "]";
}

TEST(Linearize, StateSpaceGivesItsMatrices) {
  TempDir dir;
  Eigen::MatrixXd A(3, 3), B(3, 2), C(2, 3), D(2, 2);
  A << -1.5, 0.25, 3.0, -0.125, -2.0, 1.0, 0.5, -4.0, -0.75;
  B << 1.0, -2.0, 0.5, 0.0, 3.0, 0.25;
  C << 1.0, 0.0, -1.0, 0.5, 2.0, 0.0;
  D << 0.1, 0.0, -0.3, 2.0;
  const std::string path = write_diagram(dir, "ss.yaml", R"(name: ss
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: u, type: constant, params: {value: [0.3, -0.2]}}
  - {name: sys, type: state_space, params: {A: )" + matrix_yaml(A) + ", B: " + matrix_yaml(B) + ", C: " + matrix_yaml(C) +
                                                           ", D: " + matrix_yaml(D) + R"(, x0: [1, 2, 3]}}
  - {name: sink, type: terminator}
connections:
  - u -> sys
  - sys -> sink
)");
  for (bool differences : {false, true}) {
    LinearizeOptions o;
    o.in = {"u.y"}, o.out = {"sys.y"}, o.force_differences = differences;
    const auto m = linearize_file(path, o);
    EXPECT_EQ(m.method, differences ? "central differences" : "exact");
    const double tol = differences ? 1e-8 : 1e-12;
    EXPECT_LT((m.A - A).cwiseAbs().maxCoeff(), tol);
    EXPECT_LT((m.B - B).cwiseAbs().maxCoeff(), tol);
    EXPECT_LT((m.C - C).cwiseAbs().maxCoeff(), tol);
    EXPECT_LT((m.D - D).cwiseAbs().maxCoeff(), tol);
    EXPECT_EQ(m.inputs, (std::vector<std::string>{"u.y[0]", "u.y[1]"}));
    EXPECT_EQ(m.evaluations, differences ? 2 * (3 + 2) + 1 : 1);
  }
  // One element of each: the selected column and row.
  LinearizeOptions o;
  o.in = {"u.y[1]"}, o.out = {"sys.y[0]"};
  const auto m = linearize_file(path, o);
  EXPECT_LT((m.B - B.col(1)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((m.C - C.row(0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(m.D(0, 0), D(0, 1), 1e-12);
}

TEST(Linearize, TransferFunctionHasItsResponseAndPoles) {
  TempDir dir;
  // G(s) = (2 s^2 + 3 s + 5) / (s^3 + 4 s^2 + 6 s + 4): poles -2 and -1 +- i.
  const std::string path = write_diagram(dir, "tf.yaml", R"(name: tf
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: u, type: step, params: {time: 0.5}}
  - {name: g, type: transfer_fcn, params: {num: [2, 3, 5], den: [1, 4, 6, 4]}}
  - {name: sink, type: terminator}
connections:
  - u -> g
  - g -> sink
)");
  LinearizeOptions o;
  o.in = {"u.y"}, o.out = {"g.y"};
  const auto m = linearize_file(path, o);
  EXPECT_EQ(m.method, "exact");
  for (double w : {0.01, 0.3, 1.0, 2.5, 40.0}) {
    const std::complex<double> s(0, w);
    const std::complex<double> want = (2.0 * s * s + 3.0 * s + 5.0) / (s * s * s + 4.0 * s * s + 6.0 * s + 4.0);
    EXPECT_LT(std::abs(design::response(m, w) - want), 1e-12 * std::abs(want)) << w;
  }
  auto p = design::poles(m);
  std::sort(p.begin(), p.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
  ASSERT_EQ(p.size(), 3u);
  EXPECT_LT(std::abs(p[0] - std::complex<double>(-1, -1)), 1e-12);
  EXPECT_LT(std::abs(p[1] - std::complex<double>(-2, 0)), 1e-12);
  EXPECT_LT(std::abs(p[2] - std::complex<double>(-1, 1)), 1e-12);
  auto z = design::zeros(m);  // 2 s^2 + 3 s + 5: (-3 +- i sqrt(31)) / 4
  ASSERT_EQ(z.size(), 2u);
  for (const auto& r : z) {
    const std::complex<double> want(-0.75, (r.imag() > 0 ? 1 : -1) * std::sqrt(31.0) / 4);
    EXPECT_LT(std::abs(r - want), 1e-10) << r;
  }
}

TEST(Linearize, MassSpringDamperPolesAreTheRootsOfItsCharacteristicPolynomial) {
  const std::string path = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml";
  for (double m_ : {1.0, 2.5}) {
    for (double c : {0.5, 7.0}) {  // under- and overdamped
      const double k = 2.0;
      LinearizeOptions o;
      o.in = {"force.y"}, o.out = {"pos.y"};
      const auto lm = linearize_file(path, o, ParameterSet::from_set_args({"m=" + std::to_string(m_), "c=" + std::to_string(c)}));
      const std::complex<double> disc = std::sqrt(std::complex<double>(c * c - 4 * m_ * k));
      const std::complex<double> r1 = (-c + disc) / (2 * m_), r2 = (-c - disc) / (2 * m_);
      auto p = design::poles(lm);
      ASSERT_EQ(p.size(), 2u);
      const bool straight = std::abs(p[0] - r1) < std::abs(p[0] - r2);
      EXPECT_LT(std::abs(p[0] - (straight ? r1 : r2)), 1e-12 * std::abs(r1));
      EXPECT_LT(std::abs(p[1] - (straight ? r2 : r1)), 1e-12 * std::abs(r1));
      EXPECT_NEAR(std::abs(design::response(lm, 0)), 1 / k, 1e-12);  // static gain 1/k
    }
  }
}

// theta'' = -(g/l) sin(theta) from two integrators and a function block (no partials: central differences).
TEST(Linearize, PendulumAtItsTwoEquilibria) {
  TempDir dir;
  const double g = 9.81, l = 0.7;
  const std::string path = write_diagram(dir, "pendulum.yaml", R"(name: pendulum
solver: {method: dopri5, t_end: 1}
parameters: {g: 9.81, l: 0.7, theta0: 0.0}
blocks:
  - {name: torque, type: constant, params: {value: 0}}
  - {name: accel, type: function, params: {expr: "-$g / $l * sin(u0) + u1"}}
  - {name: in, type: mux, params: {inputs: 2}}
  - {name: omega, type: integrator, params: {x0: 0}}
  - {name: theta, type: integrator, params: {x0: $theta0}}
connections:
  - theta -> in.u1
  - torque -> in.u2
  - in -> accel
  - accel -> omega
  - omega -> theta
)");
  const double w0 = std::sqrt(g / l);
  for (const char* theta0 : {"theta0=0", "theta0=3.141592653589793"}) {
    LinearizeOptions o;
    o.in = {"torque.y"}, o.out = {"theta.y"};
    const auto m = linearize_file(path, o, ParameterSet::from_set_args({theta0}));
    EXPECT_EQ(m.method, "central differences");
    auto p = design::poles(m);
    ASSERT_EQ(p.size(), 2u);
    std::sort(p.begin(), p.end(), [](auto a, auto b) { return a.real() + a.imag() < b.real() + b.imag(); });
    const bool hanging = std::string(theta0) == "theta0=0";
    const std::complex<double> want = hanging ? std::complex<double>(0, w0) : std::complex<double>(w0, 0);
    EXPECT_LT(std::abs(p[0] + want), 1e-7 * w0) << theta0;
    EXPECT_LT(std::abs(p[1] - want), 1e-7 * w0) << theta0;
  }
}


// A loop opening cuts the feedback: the closed loop k P / (1 + k P) of P = 1 / (s^2 + 2 s) and k = 4 has the
// roots of s^2 + 2 s + 4; opened at the controller's output, the plant's own poles 0 and -2 are left, and the
// loop transfer --loop gives is -(-k P) = k P.
TEST(Linearize, LoopOpeningCutsTheFeedback) {
  TempDir dir;
  const std::string path = write_diagram(dir, "loop.yaml", R"(name: loop
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: ref, type: constant, params: {value: 1}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: ctrl, type: gain, params: {k: 4}}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 2, 0]}}
connections:
  - ref -> err.u1
  - plant -> err.u2
  - err -> ctrl
  - ctrl -> plant
)");
  LinearizeOptions closed;
  closed.in = {"ref.y"}, closed.out = {"plant.y"};
  const auto c = linearize_file(path, closed);
  for (const auto& p : design::poles(c)) EXPECT_LT(std::abs(p * p + 2.0 * p + 4.0), 1e-12) << p;
  LinearizeOptions open;
  open.in = {"ctrl.y"}, open.out = {"ctrl.y"}, open.open = {"ctrl.y"};
  const auto o = linearize_file(path, open);
  EXPECT_EQ(o.method, "exact");
  for (const auto& p : design::poles(o)) EXPECT_LT(std::min(std::abs(p), std::abs(p + 2.0)), 1e-12) << p;
  for (double w : {0.1, 1.0, 7.0}) {
    const std::complex<double> s(0, w), kp = 4.0 / (s * s + 2.0 * s);
    EXPECT_LT(std::abs(design::response(o, w) + kp), 1e-12 * std::abs(kp)) << w;  // T = -k P
  }
  // Without the opening the same points see the closed loop: T = -k P / (1 + k P).
  open.open.clear();
  const auto t = linearize_file(path, open);
  const std::complex<double> s(0, 1.0), kp = 4.0 / (s * s + 2.0 * s);
  EXPECT_LT(std::abs(design::response(t, 1.0) + kp / (1.0 + kp)), 1e-12);
}

// A sampled state-space block, linearised in the z-domain at its rate.
TEST(Linearize, SampledStateSpaceGivesItsMatricesAndSampleTime) {
  TempDir dir;
  const std::string path = write_diagram(dir, "dss.yaml", R"(name: dss
solver: {method: euler, t_end: 1, dt: 0.02}
blocks:
  - {name: u, type: constant, params: {value: 0.5}}
  - {name: sys, type: discrete_state_space, params: {A: [[0.9, 0.2], [-0.1, 0.7]], B: [[1], [0.5]], C: [[1, -1]], D: [[0.25]]}, sample_time: 0.02}
  - {name: sink, type: terminator}
connections:
  - u -> sys
  - sys -> sink
)");
  LinearizeOptions o;
  o.in = {"u.y"}, o.out = {"sys.y"};
  const auto m = linearize_file(path, o);
  EXPECT_EQ(m.sample_time, 0.02);
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2), D(1, 1);
  A << 0.9, 0.2, -0.1, 0.7;
  B << 1, 0.5;
  C << 1, -1;
  D << 0.25;
  ASSERT_EQ(m.A.rows(), 2);
  EXPECT_LT((m.A - A).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((m.B - B).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((m.C - C).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((m.D - D).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(m.states, (std::vector<std::string>{"sys.z[0]", "sys.z[1]"}));
}

}  // namespace
}  // namespace blocksim::testing
