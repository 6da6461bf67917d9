// The evaluator: objective values against closed forms, averaging over columns and scenarios, failures
// (NaN/Inf runs, undefined metrics) reported per point without stopping the batch.
#include "tuning/evaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/tuning/tune_helpers.hpp"

namespace blocksim::tuning {
namespace {

using testing::pd_ise;
using testing::TempDir;

struct Rig {
  TempDir dir;
  Spec spec;
  std::shared_ptr<const Diagram> diagram;
  std::unique_ptr<Evaluator> ev;
  Rig(const std::string& diagram_text, const std::string& spec_text, unsigned threads = 1) {
    dir.write("d.yaml", diagram_text);
    spec = load_spec(dir.write("s.yaml", "diagram: d.yaml\n" + spec_text));
    diagram = Diagram::load(spec.diagram);
    ev = std::make_unique<Evaluator>(diagram, spec, threads);
  }
  PointResult at(const std::vector<double>& point) const { return ev->evaluate_one(ev->tunable_set(point)); }
};

const std::string kPdTunables =
    "tunables:\n"
    "  - {name: kp, lower: 1, upper: 25}\n"
    "  - {name: kd, lower: 0.5, upper: 20}\n";

TEST(TuneEvaluator, IseMatchesTheClosedForm) {
  const Rig s(testing::pd_diagram(),
              kPdTunables + "objective:\n  terms: [{metric: ise, scope: scope, columns: [x], ref: [r]}]\n");
  for (const auto& [kp, kd] : {std::pair{4.0, 1.0}, {25.0, 5.0}, {9.0, 2.0}}) {
    const PointResult r = s.at({kp, kd});
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.terms.size(), 1u);
    EXPECT_NEAR(r.total, pd_ise(kp, kd), 1e-4 * pd_ise(kp, kd)) << kp << ", " << kd;
    EXPECT_EQ(r.total, r.terms[0]);  // weight 1
  }
}

TEST(TuneEvaluator, ConstantAndColumnReferencesAgree) {
  // r is 1 from t = 0 on, so a constant ref of 1 is the same reference.
  const Rig s(testing::pd_diagram(), kPdTunables +
                                         "objective:\n  terms:\n"
                                         "    - {metric: mse, scope: scope, columns: [x], ref: [r]}\n"
                                         "    - {metric: mse, scope: scope, columns: [x], ref: 1}\n");
  const PointResult r = s.at({4, 1});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.terms[0], 0.0);
  EXPECT_EQ(r.terms[0], r.terms[1]);
  EXPECT_EQ(r.total, r.terms[0] + r.terms[1]);
}

TEST(TuneEvaluator, TermIsTheMeanOverColumnsAndWeightsScaleIt) {
  // Column r against ref 1 has zero error, so the mean over [x, r] is half of x's alone.
  const Rig s(testing::pd_diagram(),
              kPdTunables +
                  "objective:\n  terms:\n"
                  "    - {metric: ise, scope: scope, columns: [x], ref: 1}\n"
                  "    - {metric: ise, scope: scope, columns: [x, r], ref: 1, weight: 3}\n");
  const PointResult r = s.at({9, 2});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_DOUBLE_EQ(r.terms[1], 0.5 * r.terms[0]);
  EXPECT_DOUBLE_EQ(r.total, r.terms[0] + 3 * r.terms[1]);
}

TEST(TuneEvaluator, ScenariosAreAveraged) {
  // kd is not tuned here; two scenarios set it to 1 and 2.
  const Rig s(testing::pd_diagram(),
              "tunables: [{name: kp, lower: 1, upper: 25}]\n"
              "objective:\n  terms: [{metric: ise, scope: scope, columns: [x], ref: [r]}]\n"
              "  scenarios: [{set: {kd: 1}}, {set: {kd: 2}}]\n");
  const PointResult r = s.at({4});
  ASSERT_TRUE(r.ok) << r.error;
  const double expected = 0.5 * (pd_ise(4, 1) + pd_ise(4, 2));
  EXPECT_NEAR(r.total, expected, 1e-4 * expected);
}

TEST(TuneEvaluator, PeakAndOvershootOfAnUnderdampedResponse) {
  // kp = 4, kd = 1 (zeta = 0.25): peak = 1 + exp(-pi zeta / sqrt(1 - zeta^2)), sampled every 10 ms.
  const Rig s(testing::pd_diagram(), kPdTunables +
                                         "objective:\n  terms:\n"
                                         "    - {metric: peak, scope: scope, columns: [x]}\n"
                                         "    - {metric: overshoot, scope: scope, columns: [x], ref: [r]}\n");
  const PointResult r = s.at({4, 1});
  ASSERT_TRUE(r.ok) << r.error;
  const double zeta = 0.25, peak = 1 + std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(r.terms[0], peak, 1e-4);
  EXPECT_NEAR(r.terms[1], 100 * (peak - 1), 1e-2);
}

TEST(TuneEvaluator, ChatteringAndTotalVariationSeparateASquareWaveFromASlowSine) {
  // A 10 Hz square wave (0/1) has all its power above the 5 Hz cut-off and 20 unit edges per second; a 0.2 Hz
  // sine of amplitude 1 has none above it and a total variation of 4 per period, 0.8 per second.
  const std::string diagram = R"(name: signals
solver: {method: rk4, t_end: 10.0, dt: 0.001}
parameters: {f: 1.2566370614359172}
blocks:
  - {name: sq, type: pulse, params: {amplitude: 1.0, period: 0.1, duty: 0.5}}
  - {name: sine, type: sine, params: {amplitude: 1.0, frequency: $f}}
  - {name: scope, type: scope, params: {labels: [sq, sine]}}
connections:
  - sq -> scope.u1
  - sine -> scope.u2
)";
  const Rig s(diagram,
              "tunables: [{name: f, lower: 1, upper: 2}]\n"
              "objective:\n  terms:\n"
              "    - {metric: chattering, scope: scope, columns: [sq]}\n"
              "    - {metric: chattering, scope: scope, columns: [sine]}\n"
              "    - {metric: total_variation, scope: scope, columns: [sq]}\n"
              "    - {metric: total_variation, scope: scope, columns: [sine]}\n");
  const PointResult r = s.at({2 * M_PI * 0.2});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.terms[0], 0.95);
  EXPECT_LT(r.terms[1], 0.01);
  EXPECT_NEAR(r.terms[2], 20.0, 0.2);
  EXPECT_NEAR(r.terms[3], 0.8, 0.01);
}

TEST(TuneEvaluator, FailedRunsAreFailedEvaluationsAndTheBatchGoesOn) {
  const Rig s(testing::unstable_diagram(),
              "tunables: [{name: a, lower: -5, upper: 400}]\n"
              "objective:\n  terms: [{metric: ise, scope: scope, columns: [x], ref: 0}]\n",
              2);
  pso::Problem problem = make_problem(s.spec, *s.ev);
  const std::vector<double> points = {-1.0, 300.0, -2.0, 350.0, 1.0};
  std::vector<pso::Evaluation> out(points.size());
  s.ev->evaluate(problem, points, out);
  EXPECT_FALSE(out[0].failed) << out[0].error;
  EXPECT_TRUE(out[1].failed);
  EXPECT_NE(out[1].error.find("past solver.max_magnitude"), std::string::npos) << out[1].error;
  EXPECT_FALSE(out[2].failed);
  EXPECT_TRUE(out[3].failed);
  EXPECT_FALSE(out[4].failed);
  // a = -2: x = (1 - e^{-2t}) / 2, ISE = integral x^2 over [0, 5] = (5 - (1 - e^-10) + (1 - e^-20)/4) / 4.
  const double ise = (5 - (1 - std::exp(-10.0)) + (1 - std::exp(-20.0)) / 4) / 4;
  EXPECT_NEAR(out[2].value, ise, 1e-5);
}

TEST(TuneEvaluator, AnUndefinedMetricFailsTheEvaluationWithItsReason) {
  // a = -1: x -> 1 never reaches 90 % of a step to 2.
  const Rig s(testing::unstable_diagram(),
              "tunables: [{name: a, lower: -5, upper: -0.5}]\n"
              "objective:\n  terms: [{metric: rise_time, scope: scope, columns: [x], ref: 2}]\n");
  const PointResult r = s.at({-1});
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.run_failed);
  EXPECT_EQ(r.error, "rise_time of scope.x is nan (never reached 90 % of the step)");
  // a = -0.5: x -> 2 reaches 90 % of it: 1.8 = 2 (1 - e^{-t/2}) at t = 2 ln 10; 10 % at 2 ln(10/9).
  const PointResult ok = s.at({-0.5});
  ASSERT_TRUE(ok.ok) << ok.error;
  EXPECT_NEAR(ok.total, 2 * std::log(10.0) - 2 * std::log(10.0 / 9.0), 1e-3);
}

TEST(TuneEvaluator, ARunOverItsWallBudgetFails) {
  // 2000 steps cannot take less than a nanosecond: every run is over budget.
  const Rig s(testing::pd_diagram(),
              kPdTunables +
                  "objective:\n  terms: [{metric: ise, scope: scope, columns: [x], ref: [r]}]\n"
                  "run: {wall_budget_s: 1.0e-9}\n");
  const PointResult r = s.at({4, 1});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.run_failed);
  EXPECT_EQ(r.error.rfind("run exceeded its time budget of 1e-09 s at t=", 0), 0u) << r.error;
}

TEST(TuneEvaluator, RunOverridesApply) {
  // t_end 0.5 instead of 10: ISE over [0, 0.5] of the closed-form error of kp = 4, kd = 1 (wn = 2, zeta =
  // 1/4): e(t) = exp(-zeta wn t) (cos(wd t) + zeta / sqrt(1 - zeta^2) sin(wd t)), wd = wn sqrt(1 - zeta^2).
  const Rig part(testing::pd_diagram(),
                 kPdTunables +
                     "objective:\n  terms: [{metric: ise, scope: scope, columns: [x], ref: [r]}]\n"
                     "run: {t_end: 0.5}\n");
  EXPECT_EQ(part.ev->solver().t_end, 0.5);
  const double wn = 2, zeta = 0.25, wd = wn * std::sqrt(1 - zeta * zeta);
  const auto e = [&](double t) {
    return std::exp(-zeta * wn * t) *
           (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  double ise = 0;  // Simpson's rule, 1000 intervals
  const int n = 1000;
  const double h = 0.5 / n;
  for (int i = 0; i <= n; ++i) ise += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * e(i * h) * e(i * h);
  ise *= h / 3;
  // The metric is the trapezoidal rule over the 10 ms log grid, whose error is (dt^2 / 12) (f'(b) - f'(a))
  // for f = e^2: f'(0) = 0, f'(0.5) = 2 e e' with e'(t) = -(wn^2 / wd) exp(-zeta wn t) sin(wd t).
  const double de = -(wn * wn / wd) * std::exp(-zeta * wn * 0.5) * std::sin(wd * 0.5);
  const double trapezoid_error = 0.01 * 0.01 / 12 * (2 * e(0.5) * de);
  EXPECT_NEAR(part.at({4, 1}).total, ise + trapezoid_error, 1e-6);
}

TEST(TuneEvaluator, ResultsDoNotDependOnTheThreadCount) {
  const std::string spec =
      kPdTunables +
      "objective:\n  terms:\n"
      "    - {metric: itae, scope: scope, columns: [x], ref: [r]}\n"
      "    - {metric: chattering, scope: scope, columns: [x], weight: 0.5}\n";  // reused FFT workspaces
  const Rig one(testing::pd_diagram(), spec, 1), two(testing::pd_diagram(), spec, 2);
  std::vector<double> points;
  for (int i = 0; i < 12; ++i) points.insert(points.end(), {1.0 + 2 * i, 0.5 + 1.5 * i});
  std::vector<pso::Evaluation> a(12), b(12);
  one.ev->evaluate(make_problem(one.spec, *one.ev), points, a);
  two.ev->evaluate(make_problem(two.spec, *two.ev), points, b);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_FALSE(a[i].failed) << a[i].error;
    EXPECT_EQ(a[i].value, b[i].value) << i;
  }
}

// Early stopping rests on one claim: at any moment of a run, the partial terms are at most what the whole
// run gives. At the end of the run they must be exactly the mse terms (same sums, same order), and 0 for the
// others.
TEST(TuneEvaluator, PartialTermsOfAFinishedRunAreItsMseTermsBitForBit) {
  const Rig s(testing::pd_diagram(),
              kPdTunables +
                  "objective:\n  terms:\n"
                  "    - {metric: mse, scope: scope, columns: [x], ref: [r]}\n"
                  "    - {metric: overshoot, scope: scope, columns: [x], ref: [r]}\n"
                  "    - {metric: mse, scope: scope, columns: [x, x], ref: 1, weight: 2}\n");
  ASSERT_TRUE(s.ev->objective().has_lower_bound());
  ParameterSet set = s.ev->tunable_set(std::vector<double>{9, 1});
  RunResult run;
  const auto ctx = s.ev->run_scenario(set, 0, run);
  ASSERT_TRUE(run.ok) << run.message;
  ObjectiveWorkspace w;
  std::vector<double> full(3), partial(3);
  ASSERT_EQ(s.ev->objective().compute(*ctx, w, full), "");
  auto p = s.ev->objective().make_partial();
  const std::size_t rows = ctx->logs()[0].rows();
  s.ev->objective().partial_terms(*ctx, rows, p, partial);
  EXPECT_EQ(partial[0], full[0]);
  EXPECT_EQ(partial[1], 0.0);
  EXPECT_GT(full[1], 0.0);  // kd = 1 on kp = 9 overshoots
  EXPECT_EQ(partial[2], full[2]);
  // Counting more rows than the run has only lowers the bound.
  p.reset();
  s.ev->objective().partial_terms(*ctx, rows + 5, p, partial);
  EXPECT_LT(partial[0], full[0]);
}

TEST(TuneEvaluator, NoLowerBoundWithoutAnMseTerm) {
  // Weights are >= 0 (the spec refuses others), so every metric's bound of 0 holds; without an mse term there
  // is nothing to stop on.
  const Rig ise(testing::pd_diagram(),
                kPdTunables + "objective:\n  terms: [{metric: ise, scope: scope, columns: [x], ref: [r]}]\n");
  EXPECT_FALSE(ise.ev->objective().has_lower_bound());
  EXPECT_FALSE(ise.ev->early_stop());
  const Rig off(testing::pd_diagram(),
                kPdTunables +
                    "objective:\n  terms: [{metric: mse, scope: scope, columns: [x], ref: [r]}]\n"
                    "run: {early_stop: false}\n");
  EXPECT_TRUE(off.ev->objective().has_lower_bound());
  EXPECT_FALSE(off.ev->early_stop());
}

TEST(TuneEvaluator, AStoppedEvaluationHoldsALowerBoundAboveItsBound) {
  const Rig s(testing::pd_diagram(), kPdTunables +
                                         "objective:\n  terms:\n"
                                         "    - {metric: mse, scope: scope, columns: [x], ref: [r]}\n");
  ASSERT_TRUE(s.ev->early_stop());
  const std::vector<double> points = {25, 5, 1, 0.5};  // the optimum, and a slow, oscillating response
  std::vector<pso::Evaluation> full(2), within(2);
  const pso::Problem problem = make_problem(s.spec, *s.ev);
  s.ev->evaluate(problem, points, full);
  ASSERT_FALSE(full[0].failed || full[1].failed);
  ASSERT_GT(full[1].value, full[0].value);
  // Bounded by the good point's value: the good point runs to the end (it never passes its own value),
  // the bad one stops with a value between the bound and its true value.
  const std::vector<double> bounds = {full[0].value, full[0].value};
  s.ev->evaluate_within(problem, points, bounds, within);
  EXPECT_FALSE(within[0].stopped);
  EXPECT_EQ(within[0].value, full[0].value);
  EXPECT_TRUE(within[1].stopped);
  EXPECT_FALSE(within[1].failed);
  EXPECT_GT(within[1].value, bounds[1]);
  EXPECT_LE(within[1].value, full[1].value);
  const Evaluator::Effort e = s.ev->effort();
  EXPECT_EQ(e.evaluations, 4);
  EXPECT_EQ(e.stopped, 1);
  EXPECT_LT(e.simulated_s, e.full_s);
}

}  // namespace
}  // namespace blocksim::tuning
