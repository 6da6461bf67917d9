// The diagram Jacobian J = d f / d x that the engine assembles from the blocks' partials (scheduler/
// jacobian.cpp) for bdf and adams, against closed forms: the heated rod's matrix, a nonlinear diagram's
// hand-derived Jacobian, and when it must decline (a function block on a path, solver.jacobian: dq).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scheduler/context.hpp"
#include "scheduler/engine.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

struct Assembled {
  bool blocks = false;
  std::string why;  // why not, when not
  Eigen::MatrixXd J;
};

// The engine's Jacobian at (t, x) under bdf with the diagram's other solver settings, the modes held at
// `modes` (empty: as a run starts, all 0).
Assembled assemble(const std::shared_ptr<const Diagram>& d, const std::vector<double>& x, double t = 0,
                   const std::string& jacobian = "auto", const std::vector<double>& modes = {}) {
  Context ctx(d);
  if (!modes.empty()) ctx.modes() = modes;
  SolverSpec s = d->solver();
  s.jacobian = jacobian;
  RunOptions options;
  options.record = false;
  Engine e(ctx, s, *find_solver("bdf"), options);
  Assembled a;
  a.blocks = e.set_up_jacobian(a.why);
  if (!a.blocks) return a;
  EXPECT_EQ(static_cast<size_t>(e.nx()), x.size());
  a.J.resize(e.nx(), e.nx());
  a.J.setConstant(12345.0);  // every entry must be written
  e.jacobian(t, x.data(), a.J.data());
  return a;
}

std::shared_ptr<const Diagram> load(const std::string& rel) {
  return Diagram::load(std::string(BLOCKSIM_SOURCE_DIR) + "/" + rel);
}

// The rod's A = (1/h^2) tridiag(1, -2, 1), h = 1/51: the diagram's demux/mux shifts, gain 2 and sum, whatever
// the states are (it is linear), exactly (each entry is one product of 2601 by 1 or -2).
TEST(Jacobian, HeatRodIsItsMatrix) {
  const auto d = load("diagrams/stiff/heat_rod_50.yaml");
  std::vector<double> x(50);
  for (size_t i = 0; i < x.size(); ++i) x[i] = 0.01 * static_cast<double>(i * i) - 3.0;
  const Assembled a = assemble(d, x, 0.05);
  ASSERT_TRUE(a.blocks) << a.why;
  Eigen::MatrixXd want = Eigen::MatrixXd::Zero(50, 50);
  for (int i = 0; i < 50; ++i) {
    want(i, i) = -2 * 2601.0;
    if (i > 0) want(i, i - 1) = 2601.0;
    if (i < 49) want(i, i + 1) = 2601.0;
  }
  EXPECT_EQ(a.J, want);
}

// The same rod as one state_space block (x' = A x + B u, u = 1 the hot end): J is A, bit for bit.
TEST(Jacobian, StateSpaceIsItsAMatrix) {
  const int n = 12;
  std::ostringstream A, B;
  A << "[";
  B << "[";
  for (int i = 0; i < n; ++i) {
    A << (i ? ", [" : "[");
    for (int j = 0; j < n; ++j)
      A << (j ? ", " : "") << (i == j ? -338.0 : (i - j == 1 || j - i == 1) ? 169.0 : 0.0);
    A << "]";
    B << (i ? ", " : "") << "[" << (i == 0 ? 169.0 : 0.0) << "]";
  }
  A << "]";
  B << "]";
  TempDir dir;
  const auto d = testing::load_text(dir,
                                    "name: rod\nsolver: {method: bdf, t_end: 0.1}\nblocks:\n"
                                    "  - {name: hot, type: constant, params: {value: 1}}\n"
                                    "  - {name: rod, type: state_space, params: {A: " +
                                        A.str() + ", B: " + B.str() +
                                        ", C: [[1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]]}}\n"
                                        "  - {name: scope, type: scope}\n"
                                        "connections: [hot -> rod, rod -> scope]\n");
  const Assembled a = assemble(d, std::vector<double>(n, 0.25));
  ASSERT_TRUE(a.blocks) << a.why;
  Eigen::MatrixXd want = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    want(i, i) = -338;
    if (i > 0) want(i, i - 1) = 169;
    if (i < n - 1) want(i, i + 1) = 169;
  }
  EXPECT_EQ(a.J, want);
}

// x1' = -k x1 + x1 x2, x2' = c - b x2^2, x3' = sat(x1) - x3 / x2 (limits +-0.5) from gain, sum, product
// (and its quotient form), saturation, demux and mux; by hand
//   J = [ -k + x2   x1         0      ]
//       [ 0         -2 b x2    0      ]
//       [ 1         x3 / x2^2  -1 / x2]   (x1 inside the limits; 0 in the first column at a limit).
const char* kNonlinear = R"(name: nonlinear
solver: {method: bdf, t_end: 1.0, log_dt: 0.1}
parameters: {k: 2.0, b: 0.5, c: 3.0}
blocks:
  - {name: x,     type: integrator, params: {x0: [0.3, 1.5, -0.6]}}
  - {name: split, type: demux,      params: {outputs: 3}}
  - {name: kx1,   type: gain,       params: {k: $k}}
  - {name: x1x2,  type: product,    params: {ops: "**"}}
  - {name: dx1,   type: sum,        params: {signs: "-+"}}
  - {name: sq,    type: product,    params: {ops: "**"}}
  - {name: bsq,   type: gain,       params: {k: $b}}
  - {name: c,     type: constant,   params: {value: $c}}
  - {name: dx2,   type: sum,        params: {signs: "+-"}}
  - {name: lim,   type: saturation, params: {lower: -0.5, upper: 0.5}}
  - {name: ratio, type: product,    params: {ops: "*/"}}
  - {name: dx3,   type: sum,        params: {signs: "+-"}}
  - {name: xdot,  type: mux,        params: {inputs: 3}}
  - {name: scope, type: scope,      params: {labels: [x1, x2, x3]}}
connections:
  - x -> split
  - split.y1 -> kx1
  - split.y1 -> x1x2.u1
  - split.y2 -> x1x2.u2
  - kx1 -> dx1.u1
  - x1x2 -> dx1.u2
  - split.y2 -> sq.u1
  - split.y2 -> sq.u2
  - sq -> bsq
  - c -> dx2.u1
  - bsq -> dx2.u2
  - split.y1 -> lim
  - lim -> dx3.u1
  - split.y3 -> ratio.u1
  - split.y2 -> ratio.u2
  - ratio -> dx3.u2
  - dx1 -> xdot.u1
  - dx2 -> xdot.u2
  - dx3 -> xdot.u3
  - xdot -> x
  - x -> scope
)";

Eigen::Matrix3d nonlinear_jacobian(double x1, double x2, double x3, bool inside) {
  const double k = 2.0, b = 0.5;
  Eigen::Matrix3d J;
  J << -k + x2, x1, 0, 0, -2 * b * x2, 0, inside ? 1.0 : 0.0, x3 / (x2 * x2), -1 / x2;
  return J;
}

TEST(Jacobian, NonlinearDiagramIsItsHandDerivedJacobian) {
  TempDir dir;
  const auto d = testing::load_text(dir, kNonlinear);
  const Assembled a = assemble(d, {0.3, 1.5, -0.6}, 0.2);
  ASSERT_TRUE(a.blocks) << a.why;
  const Eigen::Matrix3d want = nonlinear_jacobian(0.3, 1.5, -0.6, true);
  EXPECT_LE((a.J - want).cwiseAbs().maxCoeff(), 1e-15) << a.J << "\nwant\n" << want;
  // Another point, x1 still inside the held mode (0: inside, as the modes start).
  const Assembled b = assemble(d, {-0.45, -2.0, 4.0});
  EXPECT_LE((b.J - nonlinear_jacobian(-0.45, -2.0, 4.0, true)).cwiseAbs().maxCoeff(), 1e-15) << b.J;
  // The saturation (the diagram's only block with a mode) held at its upper limit: its slope is 0, even at an
  // x1 back inside the limits, since a solver step computes with the held mode.
  const Assembled held = assemble(d, {0.3, 1.5, -0.6}, 0.2, "auto", {1.0});
  EXPECT_LE((held.J - nonlinear_jacobian(0.3, 1.5, -0.6, false)).cwiseAbs().maxCoeff(), 1e-15) << held.J;
}

// bdf on the same diagram with the blocks' Jacobian and with difference quotients: the same solution to
// within the tolerance, and no derivative evaluations for the blocks' Jacobians.
TEST(Jacobian, BlocksAndDifferenceQuotientsGiveTheSameRun) {
  TempDir dir;
  const auto d = testing::load_text(dir, kNonlinear);
  std::map<std::string, RunResult> runs;
  std::map<std::string, std::vector<double>> last;
  for (const char* how : {"auto", "dq"}) {
    Context ctx(d);
    SolverSpec s = d->solver();
    s.jacobian = how;
    runs[how] = simulate(ctx, s);
    ASSERT_TRUE(runs[how].ok) << runs[how].message;
    for (const char* col : {"x1", "x2", "x3"}) last[how].push_back(testing::column(ctx, "scope", col).back());
  }
  EXPECT_EQ(runs["auto"].stats.jacobian, "blocks");
  EXPECT_EQ(runs["dq"].stats.jacobian, "difference_quotients");
  EXPECT_EQ(runs["dq"].stats.jacobian_note, "solver.jacobian: dq");
  // Difference quotients cost one derivative evaluation per state and Jacobian; the blocks' none.
  EXPECT_EQ(runs["auto"].stats.dq_evaluations, 0);
  EXPECT_GT(runs["auto"].stats.jacobians, 0);
  EXPECT_EQ(runs["dq"].stats.dq_evaluations, 3 * runs["dq"].stats.jacobians);
  // Both within the tolerance (rtol 1e-6, atol 1e-9 by default) of each other: a few units of it.
  for (size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(last["auto"][i], last["dq"][i], 20 * (1e-6 * std::abs(last["dq"][i]) + 1e-9)) << "x" << i + 1;
}

// A function block (muparser: no symbolic derivative) on a path from a state to a derivative: CVODE's
// difference quotients, and the reason names it. The same block off every such path (it reads only time, or
// feeds only a scope) does not matter.
TEST(Jacobian, FunctionBlockOnAPathMeansDifferenceQuotients) {
  TempDir dir;
  const auto d = testing::load_text(dir, R"(name: cubic
solver: {method: bdf, t_end: 1.0}
blocks:
  - {name: x,     type: integrator, params: {x0: 1}}
  - {name: f,     type: function,   params: {expr: "-u0^3"}}
  - {name: scope, type: scope}
connections: [x -> f, f -> x, x -> scope]
)");
  const Assembled a = assemble(d, {1.0});
  EXPECT_FALSE(a.blocks);
  EXPECT_EQ(a.why, "block 'f' (function) gives no partials");

  const auto off_path = testing::load_text(dir, R"yaml(name: forced
solver: {method: bdf, t_end: 1.0}
blocks:
  - {name: clock, type: clock}
  - {name: force, type: function, params: {expr: "sin(u0)"}}
  - {name: decay, type: gain,     params: {k: -4}}
  - {name: sum,   type: sum,      params: {signs: "++"}}
  - {name: x,     type: integrator, params: {x0: 1}}
  - {name: shown, type: function, params: {expr: "u0^2"}}
  - {name: scope, type: scope}
connections: [clock -> force, force -> sum.u1, decay -> sum.u2, sum -> x, x -> decay, x -> shown, shown -> scope]
)yaml",
                                           {}, "forced.yaml");
  const Assembled b = assemble(off_path, {0.7}, 0.3);
  ASSERT_TRUE(b.blocks) << b.why;
  EXPECT_EQ(b.J(0, 0), -4.0);

  EXPECT_FALSE(assemble(off_path, {0.7}, 0.3, "dq").blocks);
}

// `blocksim run --stats`: which Jacobian, and the derivative evaluations the difference quotients took
// (50 per Jacobian on the 50-state rod), none with the blocks'.
TEST(Jacobian, StatsSayWhichJacobian) {
  const auto stats = [](const std::vector<std::string>& extra) {
    TempDir out;
    std::vector<std::string> args{"run", "--out", out.path(), "--stats"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = testing::run_blocksim(args, testing::ProcessOptions().in(BLOCKSIM_SOURCE_DIR));
    EXPECT_EQ(r.status, 0) << r.err;
    std::map<std::string, std::string> s;
    std::istringstream in(r.out);
    for (std::string line; std::getline(in, line);) {
      const auto sp = line.find(' ');
      if (sp != std::string::npos) s[line.substr(0, sp)] = line.substr(sp + 1);
    }
    return s;
  };
  auto blocks = stats({"diagrams/stiff/heat_rod_50.yaml"});
  EXPECT_EQ(blocks["jacobian"], "blocks");
  EXPECT_EQ(blocks.count("jacobian_note"), 0u);
  EXPECT_GT(std::stoll(blocks["jacobians"]), 0);
  EXPECT_EQ(blocks["dq_evaluations"], "0");

  TempDir dir;
  const std::string dq = dir.write(
      "rod_dq.yaml", std::regex_replace(testing::read_file(std::string(BLOCKSIM_SOURCE_DIR) +
                                                           "/diagrams/stiff/heat_rod_50.yaml"),
                                        std::regex("atol: 1.0e-10\\}"), "atol: 1.0e-10, jacobian: dq}"));
  auto q = stats({dq});
  EXPECT_EQ(q["jacobian"], "difference_quotients");
  EXPECT_EQ(q["jacobian_note"], "solver.jacobian: dq");
  EXPECT_EQ(std::stoll(q["dq_evaluations"]), 50 * std::stoll(q["jacobians"]));
  EXPECT_GE(std::stoll(q["evaluations"]), std::stoll(q["dq_evaluations"]));

  auto vdpol = stats({"diagrams/stiff/vdpol.yaml"});
  EXPECT_EQ(vdpol["jacobian"], "difference_quotients");
  EXPECT_EQ(vdpol["jacobian_note"], "block 'f1' (function) gives no partials");

  auto rk4 = stats({"diagrams/stiff/heat_rod_50.yaml", "--solver", "rk4", "--dt", "1e-5"});
  EXPECT_EQ(rk4["jacobian"], "none");
}

}  // namespace
}  // namespace blocksim
