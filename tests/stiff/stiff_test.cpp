// The stiff diagrams of diagrams/stiff/ (ROBER, HIRES, VDPOL of the Bari test set, the 50-state heated rod)
// and the stiff examples, two ways:
// - Equations: each diagram, switched to dopri5 over a short span where an explicit solver copes, against
//   the problem's equations integrated here by classical RK4 at a fine fixed step. This checks the
//   transcription into blocks and runs today.
// - Reference: each diagram as shipped (solver bdf, the test set's tolerances) to its end, against the
//   published reference solution in the weighted norm max_i |y_i - ref_i| / (rtol |ref_i| + atol). Until
//   the bdf solver is in the build these skip, saying so, when the loader rejects the method "bdf"; once
//   it is, they run.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <ostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "scheduler/context.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/run_helpers.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

using testing::TempDir;
using Vec = std::vector<double>;
using Rhs = std::function<void(const Vec&, Vec&)>;

std::string source_file(const std::string& rel) {
  return std::string(BLOCKSIM_SOURCE_DIR) + "/" + rel;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The diagram's text with its one-line `solver: {...}` replaced.
std::string with_solver(const std::string& text, const std::string& solver) {
  const std::regex line(R"(\nsolver: \{[^\n]*\})");
  EXPECT_TRUE(std::regex_search(text, line)) << "no one-line solver: {...} in the diagram";
  return std::regex_replace(text, line, "\nsolver: {" + solver + "}",
                            std::regex_constants::format_first_only);
}

// The last row of a scope, without t.
Vec final_row(const Context& ctx, const std::string& scope) {
  const ScopeLog* log = ctx.log(scope);
  if (!log || log->rows() == 0) throw std::logic_error("no rows in scope " + scope);
  Vec y;
  for (int c = 1; c <= log->width; ++c) y.push_back(log->at(log->rows() - 1, c));
  return y;
}

// max_i |y_i - ref_i| / (rtol |ref_i| + atol): 1 is an error of one tolerance unit, as CVODE weighs it.
double weighted_error(const Vec& y, const Vec& ref, double rtol, double atol) {
  EXPECT_EQ(y.size(), ref.size());
  double w = 0;
  for (size_t i = 0; i < std::min(y.size(), ref.size()); ++i)
    w = std::max(w, std::abs(y[i] - ref[i]) / (rtol * std::abs(ref[i]) + atol));
  return w;
}

// Correct digits, -log10 max_i |y_i - ref_i| / |ref_i| (the test set's scd).
double scd(const Vec& y, const Vec& ref) {
  double e = 0;
  for (size_t i = 0; i < y.size(); ++i) e = std::max(e, std::abs(y[i] - ref[i]) / std::abs(ref[i]));
  return -std::log10(e);
}

// Classical RK4 from y0 over [0, t_end] in `steps` equal steps.
Vec rk4(const Rhs& f, Vec y, double t_end, int steps) {
  const size_t n = y.size();
  const double h = t_end / steps;
  Vec k1(n), k2(n), k3(n), k4(n), tmp(n);
  for (int s = 0; s < steps; ++s) {
    f(y, k1);
    for (size_t i = 0; i < n; ++i) tmp[i] = y[i] + h / 2 * k1[i];
    f(tmp, k2);
    for (size_t i = 0; i < n; ++i) tmp[i] = y[i] + h / 2 * k2[i];
    f(tmp, k3);
    for (size_t i = 0; i < n; ++i) tmp[i] = y[i] + h * k3[i];
    f(tmp, k4);
    for (size_t i = 0; i < n; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return y;
}

// The equations as the test set's src/problems/{rober,hires,vdpol}.f write them.
void rober(const Vec& y, Vec& f) {
  f[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
  f[2] = 3e7 * y[1] * y[1];
  f[1] = -f[0] - f[2];
}

void hires(const Vec& y, Vec& f) {
  f[0] = -1.71 * y[0] + 0.43 * y[1] + 8.32 * y[2] + 0.0007;
  f[1] = 1.71 * y[0] - 8.75 * y[1];
  f[2] = -10.03 * y[2] + 0.43 * y[3] + 0.035 * y[4];
  f[3] = 8.32 * y[1] + 1.71 * y[2] - 1.12 * y[3];
  f[4] = -1.745 * y[4] + 0.43 * (y[5] + y[6]);
  f[5] = -280 * y[5] * y[7] + 0.69 * y[3] + 1.71 * y[4] - 0.43 * y[5] + 0.69 * y[6];
  f[6] = 280 * y[5] * y[7] - 1.81 * y[6];
  f[7] = -f[6];
}

void vdpol(const Vec& y, Vec& f) {
  f[0] = y[1];
  f[1] = ((1 - y[0] * y[0]) * y[1] - y[0]) / 1e-6;
}

constexpr int kRod = 50;
constexpr double kRodK = (kRod + 1.0) * (kRod + 1.0);  // 1/h^2, h = 1/51

void heat_rod(const Vec& y, Vec& f) {
  for (int i = 0; i < kRod; ++i) {
    const double left = i > 0 ? y[i - 1] : 1.0;  // the end x = 0 held at 1
    const double right = i < kRod - 1 ? y[i + 1] : 0.0;
    f[i] = kRodK * (left + right - 2 * y[i]);
  }
}

// The rod's exact solution from x(0) = 0 (diagrams/stiff/heat_rod_50.yaml).
Vec heat_rod_exact(double t) {
  const double m = kRod + 1.0, pi = std::numbers::pi;
  Vec ss(kRod), x(kRod);
  for (int j = 1; j <= kRod; ++j) ss[j - 1] = 1.0 - j / m;
  x = ss;
  for (int k = 1; k <= kRod; ++k) {
    const double lambda = -4 * kRodK * std::pow(std::sin(k * pi / (2 * m)), 2);
    double c = 0;
    for (int j = 1; j <= kRod; ++j) c -= std::sqrt(2 / m) * std::sin(j * k * pi / m) * ss[j - 1];
    for (int j = 1; j <= kRod; ++j)
      x[j - 1] += c * std::exp(lambda * t) * std::sqrt(2 / m) * std::sin(j * k * pi / m);
  }
  return x;
}

struct StiffCase {
  const char* file;  // under diagrams/
  Rhs f;
  Vec y0;
  double short_t_end;  // where dopri5 and RK4 cope
  int rk4_steps;       // fine enough that RK4's error is far below dopri5's tolerance
  Vec reference;       // at the diagram's t_end
  long cvode_steps;    // what CVODE called directly takes at the diagram's settings (bench/cvode_plain.cpp)
};

// Reference values: the Test Set for IVP Solvers (University of Bari, Mazzia & Magherini), subroutines
// solut / hiressol of src/problems/rober.f, hires.f, vdpol.f (RADAU / RADAU5 at rtol = atol = h0 = 1.1e-18,
// uround 1.01e-19), as the diagrams quote them; the rod's exact solution.
std::vector<StiffCase> cases() {
  return {
      {"stiff/rober.yaml",
       rober,
       {1.0, 0.0, 0.0},
       1e-2,
       20000,
       {0.2083340149701255e-07, 0.8333360770334713e-13, 0.9999999791665050e+00},
       2111},
      {"stiff/hires.yaml",
       hires,
       {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0057},
       1.0,
       20000,
       {0.7371312573325668e-3, 0.1442485726316185e-3, 0.5888729740967575e-4, 0.1175651343283149e-2,
        0.2386356198831331e-2, 0.6238968252742796e-2, 0.2849998395185769e-2, 0.2850001604814231e-2},
       976},
      {"stiff/vdpol.yaml",
       vdpol,
       {2.0, 0.0},
       1e-3,
       200000,
       {0.1706167732170483e+01, -0.8928097010247975e+00},
       3108},
      {"stiff/heat_rod_50.yaml", heat_rod, Vec(kRod, 0.0), 1e-3, 20000, heat_rod_exact(0.1), 355},
  };
}

// GoogleTest names a failing case by this instead of the struct's bytes.
void PrintTo(const StiffCase& c, std::ostream* os) {
  *os << c.file;
}

class StiffDiagram : public ::testing::TestWithParam<StiffCase> {};

std::string case_name(const ::testing::TestParamInfo<StiffCase>& info) {
  std::string s = info.param.file;
  s = s.substr(s.find('/') + 1);
  s = s.substr(0, s.find('.'));
  return s;
}

TEST_P(StiffDiagram, MatchesItsEquationsOverAShortSpanOnDopri5) {
  const StiffCase& c = GetParam();
  TempDir dir;
  const std::string t = std::to_string(c.short_t_end);
  const std::string text =
      with_solver(read_text(source_file("diagrams/" + std::string(c.file))),
                  "method: dopri5, t_end: " + t + ", log_dt: " + t + ", rtol: 1.0e-10, atol: 1.0e-14");
  auto d = testing::load_text(dir, text);
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_TRUE(r.ok) << r.message;
  const Vec got = final_row(ctx, "scope");
  const Vec want = rk4(c.f, c.y0, c.short_t_end, c.rk4_steps);
  // 1e-10 / 1e-14 asked of dopri5; 100 units leaves room for its global error, and a wrong coefficient in a
  // block would be off by orders of magnitude more.
  EXPECT_LT(weighted_error(got, want, 1e-10, 1e-14), 100) << c.file;
}

// Whether `error` is the loader's rejection of the method "bdf" (the solver not in this build yet).
bool bdf_missing(const std::string& error) {
  return error.find("unknown solver method 'bdf'") != std::string::npos;
}

#define SKIP_WITHOUT_BDF(load_expr, out)                                                       \
  try {                                                                                        \
    out = (load_expr);                                                                         \
  } catch (const InputError& e) {                                                              \
    if (bdf_missing(e.what()))                                                                 \
      GTEST_SKIP() << "skipped: this build's loader rejects solver method 'bdf' (" << e.what() \
                   << "); the test runs once the CVODE solvers are in";                        \
    throw;                                                                                     \
  }

TEST_P(StiffDiagram, MatchesTheReferenceSolutionWithBdf) {
  const StiffCase& c = GetParam();
  std::shared_ptr<const Diagram> d;
  SKIP_WITHOUT_BDF(Diagram::load(source_file("diagrams/" + std::string(c.file))), d);
  ASSERT_EQ(d->solver().method, "bdf");
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_TRUE(r.ok) << r.message;
  const Vec got = final_row(ctx, "scope");
  const double w = weighted_error(got, c.reference, d->solver().rtol, d->solver().atol);
  // A BDF code controls the local error per step; the global error at the end is a few tolerance units.
  // CVODE called directly at these settings (bench/cvode_plain.cpp) lands 1 (rod) to 23 (VDPOL) units
  // from the reference. 100 allows a different but sound step sequence (blocksim lands on log times and
  // breakpoints) and still fails a solver two digits worse than CVODE's own, or one that drops a state.
  EXPECT_LT(w, 100) << c.file << ": " << r.stats.steps << " steps, scd " << scd(got, c.reference);
  // The same method at the same tolerances: the step count may differ by the steps that land on log
  // times and by a different step-size heuristic, not by a factor of 3 (an explicit method needs
  // 1e4-1e7 steps here).
  EXPECT_LE(r.stats.steps, 3 * c.cvode_steps) << c.file;
  RecordProperty("weighted_error", std::to_string(w));
  RecordProperty("scd", std::to_string(scd(got, c.reference)));
}

TEST_P(StiffDiagram, ValidatesAsShipped) {
  const auto r = testing::run_blocksim({"validate", source_file("diagrams/" + std::string(GetParam().file))});
  if (r.status != 0 && bdf_missing(r.err))
    GTEST_SKIP() << "skipped: blocksim validate rejects solver method 'bdf' in this build: " << r.err;
  EXPECT_EQ(r.status, 0) << r.err;
}

INSTANTIATE_TEST_SUITE_P(TestSet, StiffDiagram, ::testing::ValuesIn(cases()), case_name);

// The stiff DC motor of diagrams/examples/stiff_motor.yaml: linear, so its exact solution on [0, 2) (before
// the load step) is x(t) = x_ss + V exp(Lambda t) V^-1 (x(0) - x_ss) for x = (i, w).
Vec motor_exact(double t) {
  const double R = 1.0, L = 1e-3, Ke = 0.1, Kt = 0.1, J = 0.01, b = 1e-4, V = 12.0;
  Eigen::Matrix2d a;
  a << -R / L, -Ke / L, Kt / J, -b / J;
  const Eigen::Vector2d u(V / L, 0.0);
  const Eigen::Vector2d ss = -a.partialPivLu().solve(u);
  Eigen::EigenSolver<Eigen::Matrix2d> es(a);
  const Eigen::Matrix2cd vecs = es.eigenvectors();
  const Eigen::Vector2cd lam = es.eigenvalues();
  const Eigen::Vector2cd c =
      vecs.partialPivLu().solve((Eigen::Vector2d::Zero() - ss).cast<std::complex<double>>());
  Eigen::Vector2cd x = ss.cast<std::complex<double>>();
  for (int k = 0; k < 2; ++k) x += vecs.col(k) * c(k) * std::exp(lam(k) * t);
  return {x(0).real(), x(1).real()};
}

double motor_run_error(const std::string& text) {
  TempDir dir;
  auto d = testing::load_text(dir, text);
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  EXPECT_TRUE(r.ok) << r.message;
  // The row at t = 1.5 s: log_dt 0.001.
  const ScopeLog* log = ctx.log("scope");
  const size_t row = 1500;
  EXPECT_NEAR(log->at(row, 0), 1.5, 1e-12);
  const Vec got{log->at(row, 1), log->at(row, 2)};
  return weighted_error(got, motor_exact(1.5), 1e-6, 1e-9);
}

TEST(StiffMotor, FollowsTheExactSolutionOnDopri5) {
  const std::string text =
      with_solver(read_text(source_file("diagrams/examples/stiff_motor.yaml")),
                  "method: dopri5, t_end: 1.5, log_dt: 0.001, rtol: 1.0e-8, atol: 1.0e-11");
  EXPECT_LT(motor_run_error(text), 10);
}

TEST(StiffMotor, FollowsTheExactSolutionWithBdf) {
  const std::string path = source_file("diagrams/examples/stiff_motor.yaml");
  std::shared_ptr<const Diagram> d;
  SKIP_WITHOUT_BDF(Diagram::load(path), d);
  // Its own tolerances (rtol 1e-6, atol 1e-9); the same bound of 100 units as the test set's problems.
  EXPECT_LT(motor_run_error(read_text(path)), 100);
}

// The Jacobian from the blocks' partials (jacobian: auto, the default) against CVODE's difference quotients
// (jacobian: dq) on the two shipped stiff diagrams built only of blocks that give partials: both runs within
// the bound above of the closed form, within a few tolerance units of each other, and the blocks' run
// without the difference quotients' one derivative evaluation per state and Jacobian.
struct JacobianRuns {
  RunResult blocks, dq;
  Vec y_blocks, y_dq;
};

JacobianRuns run_both(const std::string& rel, const std::function<Vec(const Context&)>& pick) {
  const auto d = Diagram::load(source_file(rel));
  JacobianRuns runs;
  for (const char* how : {"auto", "dq"}) {
    SolverSpec s = d->solver();
    s.jacobian = how;
    Context ctx(d);
    const RunResult r = simulate(ctx, s);
    EXPECT_TRUE(r.ok) << r.message;
    (std::string(how) == "auto" ? runs.blocks : runs.dq) = r;
    (std::string(how) == "auto" ? runs.y_blocks : runs.y_dq) = pick(ctx);
  }
  EXPECT_EQ(runs.blocks.stats.jacobian, "blocks");
  EXPECT_EQ(runs.dq.stats.jacobian, "difference_quotients");
  EXPECT_EQ(runs.blocks.stats.dq_evaluations, 0);
  EXPECT_GT(runs.blocks.stats.jacobians, 0);
  return runs;
}

TEST(StiffJacobian, HeatRodBlocksAgreeWithDifferenceQuotients) {
  const auto r =
      run_both("diagrams/stiff/heat_rod_50.yaml", [](const Context& c) { return final_row(c, "scope"); });
  const Vec exact = heat_rod_exact(0.1);
  EXPECT_LT(weighted_error(r.y_blocks, exact, 1e-8, 1e-10), 100);
  EXPECT_LT(weighted_error(r.y_dq, exact, 1e-8, 1e-10), 100);
  EXPECT_LT(weighted_error(r.y_blocks, r.y_dq, 1e-8, 1e-10), 100);
  EXPECT_EQ(r.dq.stats.dq_evaluations, kRod * r.dq.stats.jacobians);
  EXPECT_LT(r.blocks.stats.evaluations, r.dq.stats.evaluations);
}

TEST(StiffJacobian, StiffMotorBlocksAgreeWithDifferenceQuotients) {
  const auto at_1_5 = [](const Context& c) {
    const ScopeLog* log = c.log("scope");
    return Vec{log->at(1500, 1), log->at(1500, 2)};
  };
  const auto r = run_both("diagrams/examples/stiff_motor.yaml", at_1_5);
  EXPECT_LT(weighted_error(r.y_blocks, motor_exact(1.5), 1e-6, 1e-9), 100);
  EXPECT_LT(weighted_error(r.y_dq, motor_exact(1.5), 1e-6, 1e-9), 100);
  EXPECT_LT(weighted_error(r.y_blocks, r.y_dq, 1e-6, 1e-9), 100);
  EXPECT_EQ(r.dq.stats.dq_evaluations, 2 * r.dq.stats.jacobians);
}

// The Robertson example: y1 + y2 + y3 = 1 holds for the exact solution (the three rates sum to zero), and
// BDF keeps linear invariants to rounding and the Newton tolerance.
TEST(RobertsonExample, ConservesMassWithBdf) {
  std::shared_ptr<const Diagram> d;
  SKIP_WITHOUT_BDF(Diagram::load(source_file("diagrams/examples/robertson.yaml")), d);
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_TRUE(r.ok) << r.message;
  const Vec y = final_row(ctx, "scope");
  ASSERT_EQ(y.size(), 3u);
  EXPECT_NEAR(y[0] + y[1] * 1e-4 + y[2], 1.0, 1e-6);
  EXPECT_GT(y[2], 0.2);  // by t = 40 more than a fifth of A has become C
}

TEST(RobertsonExample, LoadsAndRunsOnDopri5) {
  const std::string text =
      with_solver(read_text(source_file("diagrams/examples/robertson.yaml")),
                  "method: dopri5, t_end: 0.1, log_dt: 0.01, rtol: 1.0e-8, atol: 1.0e-14");
  TempDir dir;
  auto d = testing::load_text(dir, text);
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const Vec y = final_row(ctx, "scope");
  const Vec want = rk4(rober, {1.0, 0.0, 0.0}, 0.1, 100000);
  EXPECT_LT(weighted_error(y, {want[0], want[1] * 1e4, want[2]}, 1e-8, 1e-10), 100);
}

}  // namespace
}  // namespace blocksim
