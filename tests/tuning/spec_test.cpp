// Every input error of a tune spec: FILE:LINE:COL, the message, and "did you mean" where a name is close.
#include <gtest/gtest.h>

#include "tests/support/error_text.hpp"
#include "tests/tuning/tune_helpers.hpp"
#include "tuning/evaluator.hpp"
#include "tuning/spec.hpp"

namespace blocksim::tuning {
namespace {

using testing::TempDir;

// Loads `spec` (next to the PD diagram, as s.yaml) the way the tuner does: the spec, then the diagram and the
// evaluator (which resolves names against the diagram). Returns the formatted error with the folder removed,
// or "" when everything is accepted.
std::string error_of(const std::string& spec) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const std::string path = dir.write("s.yaml", spec);
  return dir.relative(testing::error_text([&] {
    const Spec s = load_spec(path);
    require_tunables(s);
    Evaluator ev(Diagram::load(s.diagram), s, 1);
  }));
}

const std::string kTunables =
    "tunables:\n"
    "  - {name: kp, lower: 1, upper: 25}\n";
const std::string kTerms =
    "objective:\n"
    "  terms:\n"
    "    - {metric: ise, scope: scope, columns: [x], ref: [r]}\n";

// The error of a good spec (pd.yaml, kTunables, kTerms) with `more` after it: it starts on line 7.
std::string error_with(const std::string& more) {
  return error_of("diagram: pd.yaml\n" + kTunables + kTerms + more);
}

TEST(TuneSpec, GoodSpecIsAccepted) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTunables + kTerms), "");
}

TEST(TuneSpec, UnknownTopLevelKeyWithSuggestion) {
  EXPECT_EQ(error_of("diagram: pd.yaml\ntunabels: []\n" + kTerms),
            "s.yaml:2:1: error: unknown key 'tunabels' in a tune spec\n"
            "s.yaml:2:1: note: did you mean 'tunables'?");
}

TEST(TuneSpec, MissingDiagramFile) {
  TempDir dir;
  const std::string path = dir.write("s.yaml", "diagram: nothere.yaml\n" + kTunables + kTerms);
  try {
    load_spec(path);
    FAIL() << "accepted a missing diagram";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_EQ(e.loc().col, 10);
    EXPECT_EQ(std::string(e.what()),
              "diagram file 'nothere.yaml' not found (looked for " + dir.path() + "/nothere.yaml)");
  }
}

TEST(TuneSpec, NoDiagramKey) {
  EXPECT_EQ(error_of(kTunables + kTerms),
            "s.yaml:1:1: error: the tune spec has no 'diagram' (the diagram file to tune)");
}

TEST(TuneSpec, NoTunablesForTune) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTerms),
            "s.yaml:1:1: error: the tune spec has no 'tunables' (the parameters to tune)");
}

TEST(TuneSpec, UpperMustExceedLower) {
  EXPECT_EQ(error_of("diagram: pd.yaml\ntunables:\n  - {name: kp, lower: 5, upper: 5}\n" + kTerms),
            "s.yaml:3:33: error: tunable 'kp': upper (5) must be greater than lower (5)");
}

TEST(TuneSpec, LogScaleNeedsPositiveLower) {
  EXPECT_EQ(
      error_of("diagram: pd.yaml\ntunables:\n  - {name: kd, lower: 0, upper: 5, scale: log}\n" + kTerms),
      "s.yaml:3:23: error: tunable 'kd' has scale log, so lower must be > 0");
}

TEST(TuneSpec, UnknownScaleWithSuggestion) {
  EXPECT_EQ(
      error_of("diagram: pd.yaml\ntunables:\n  - {name: kd, lower: 1, upper: 5, scale: lgo}\n" + kTerms),
      "s.yaml:3:43: error: unknown scale 'lgo' (linear or log)\n"
      "s.yaml:3:43: note: did you mean 'log'?");
}

TEST(TuneSpec, TunableListedTwice) {
  EXPECT_EQ(error_of("diagram: pd.yaml\ntunables:\n  - {name: kp, lower: 1, upper: 2}\n"
                     "  - {name: kp, lower: 1, upper: 3}\n" +
                     kTerms),
            "s.yaml:4:12: error: tunable 'kp' is listed twice");
}

TEST(TuneSpec, UnknownDiagramParameterAtTheTunable) {
  EXPECT_EQ(error_of("diagram: pd.yaml\ntunables:\n  - {name: kq, lower: 1, upper: 2}\n" + kTerms),
            "s.yaml:3:12: error: diagram 'pd_mass' has no parameter 'kq'\n"
            "s.yaml:3:12: note: did you mean 'kp'?");
}

TEST(TuneSpec, UnknownBlockParameterAtTheTunable) {
  EXPECT_EQ(error_of("diagram: pd.yaml\ntunables:\n  - {name: p.kk, lower: 1, upper: 2}\n" + kTerms),
            "s.yaml:3:12: error: block 'p' of type 'gain' has no parameter 'kk'\n"
            "s.yaml:3:12: note: did you mean 'k'?");
}

TEST(TuneSpec, IndexPastTheEndOfAVector) {
  EXPECT_EQ(error_of("diagram: pd.yaml\ntunables:\n  - {name: \"p.k[3]\", lower: 1, upper: 2}\n" + kTerms),
            "s.yaml:3:12: error: 'p.k[3]': index 3 is out of range (k has 1 elements)");
}

TEST(TuneSpec, UnknownMetricWithSuggestionAndList) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTunables +
                     "objective:\n  terms:\n    - {metric: mes, scope: scope, columns: [x], ref: [r]}\n"),
            "s.yaml:6:16: error: unknown metric 'mes'\n"
            "s.yaml:6:16: note: did you mean 'mse'?\n"
            "s.yaml:6:16: note: the metrics are: mse, iae, ise, itae, overshoot, rise_time, settling_time, "
            "steady_state_error, final_error, peak, chattering, total_variation, reversals, rms");
}

TEST(TuneSpec, UnknownTermKeyWithSuggestion) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTunables +
                     "objective:\n  terms:\n    - {metric: ise, scope: scope, column: [x], ref: [r]}\n"),
            "s.yaml:6:35: error: unknown key 'column' in an objective term\n"
            "s.yaml:6:35: note: did you mean 'columns'?");
}

TEST(TuneSpec, UnknownScopeWithSuggestion) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTunables +
                     "objective:\n  terms:\n    - {metric: ise, scope: scoep, columns: [x], ref: [r]}\n"),
            "s.yaml:6:28: error: diagram 'pd_mass' has no scope 'scoep'\n"
            "s.yaml:6:28: note: did you mean 'scope'?\n"
            "s.yaml:6:28: note: its scopes are: scope");
}

TEST(TuneSpec, UnknownColumnWithSuggestion) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTunables +
                     "objective:\n  terms:\n    - {metric: ise, scope: scope, columns: [x], ref: [rr]}\n"),
            "s.yaml:6:55: error: scope 'scope' has no column 'rr'\n"
            "s.yaml:6:55: note: did you mean 'r'?\n"
            "s.yaml:6:55: note: its columns are: x, r");
}

TEST(TuneSpec, ScopeFoundByFileStemToo) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTunables +
                     "objective:\n  terms:\n    - {metric: ise, scope: response, columns: [x], ref: [r]}\n"),
            "");
}

TEST(TuneSpec, ErrorMetricNeedsARef) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTunables +
                     "objective:\n  terms:\n    - {metric: mse, scope: scope, columns: [x]}\n"),
            "s.yaml:6:7: error: metric 'mse' needs 'ref': a column or a number per column");
}

TEST(TuneSpec, RefCountMustMatchColumns) {
  EXPECT_EQ(
      error_of("diagram: pd.yaml\n" + kTunables +
               "objective:\n  terms:\n    - {metric: mse, scope: scope, columns: [x, r], ref: [1, 2, 3]}\n"),
      "s.yaml:6:57: error: ref has 3 entries for 2 columns (give one per column, or one for all)");
}

TEST(TuneSpec, TorqueMetricTakesNoRef) {
  EXPECT_EQ(
      error_of("diagram: pd.yaml\n" + kTunables +
               "objective:\n  terms:\n    - {metric: chattering, scope: scope, columns: [x], ref: [r]}\n"),
      "s.yaml:6:61: error: metric 'chattering' measures a signal on its own and takes no 'ref'");
}

TEST(TuneSpec, BandOnlyForSettlingTime) {
  EXPECT_EQ(
      error_of(
          "diagram: pd.yaml\n" + kTunables +
          "objective:\n  terms:\n    - {metric: ise, scope: scope, columns: [x], ref: [r], band: 0.05}\n"),
      "s.yaml:6:65: error: 'band' applies to metric settling_time only");
}

TEST(TuneSpec, NegativeWeight) {
  EXPECT_EQ(
      error_of(
          "diagram: pd.yaml\n" + kTunables +
          "objective:\n  terms:\n    - {metric: ise, scope: scope, columns: [x], ref: [r], weight: -1}\n"),
      "s.yaml:6:67: error: weight must be >= 0");
}

TEST(TuneSpec, ScenarioMustNotSetATunable) {
  EXPECT_EQ(
      error_with("  scenarios: [{set: {kp: 2}}]\n"),
      "s.yaml:7:22: error: scenario sets 'kp', which is tuned; a scenario may only set other parameters");
}

TEST(TuneSpec, ScenarioNamesAreChecked) {
  EXPECT_EQ(error_with("  scenarios: [{}, {set: {kx: 2}}]\n"),
            "s.yaml:7:26: error: diagram 'pd_mass' has no parameter 'kx'\n"
            "s.yaml:7:26: note: did you mean 'kp'?");
}

TEST(TuneSpec, UnknownVariantWithSuggestion) {
  EXPECT_EQ(error_with("pso: {variant: constriciton}\n"),
            "s.yaml:7:16: error: unknown variant 'constriciton' (inertia, constriction or random)\n"
            "s.yaml:7:16: note: did you mean 'constriction'?");
}

TEST(TuneSpec, UnknownPsoKeyWithSuggestion) {
  EXPECT_EQ(error_with("pso: {particle: 10}\n"),
            "s.yaml:7:7: error: unknown key 'particle' in pso\n"
            "s.yaml:7:7: note: did you mean 'particles'?");
}

TEST(TuneSpec, ParticlesMustBeAWholeNumber) {
  EXPECT_EQ(error_with("pso: {particles: 2.5}\n"),
            "s.yaml:7:18: error: particles must be a whole number, got '2.5'");
}

TEST(TuneSpec, WIsNotForConstriction) {
  EXPECT_EQ(
      error_with("pso: {variant: constriction, w: 0.5}\n"),
      "s.yaml:7:33: error: w is not used by the constriction variant (its factor chi comes from c1 + c2)");
}

TEST(TuneSpec, WScheduleNeedsTwoValues) {
  EXPECT_EQ(error_with("pso: {w: [0.9, 0.6, 0.4]}\n"), "s.yaml:7:10: error: w is a number or [start, end]");
}

TEST(TuneSpec, ConstrictionNeedsPhiAboveFour) {
  EXPECT_EQ(
      error_with("pso: {variant: constriction, c1: 1, c2: 1}\n"),
      "s.yaml:7:6: error: PSO options: the constriction variant needs c1 + c2 > 4 (Clerc-Kennedy; usually "
      "2.05 + 2.05)");
}

TEST(TuneSpec, RunOverridesAreValidated) {
  EXPECT_EQ(
      error_with("run: {dt: 0.003}\n"),
      "s.yaml:7:6: error: with the run overrides, log_dt (0.01) must be a whole multiple of dt (0.003) for "
      "the fixed-step solver rk4\n"
      "s.yaml:7:6: note: the diagram's setting is at pd.yaml:2:53");
  EXPECT_EQ(error_with("run: {method: rk5}\n"),
            "s.yaml:7:15: error: unknown solver method 'rk5'\n"
            "s.yaml:7:15: note: did you mean 'rk4'?\n"
            "s.yaml:7:15: note: the solvers are: euler, rk4 (fixed step dt); dopri5, bdf, adams (variable "
            "step, rtol/atol; bdf for stiff systems)");
}

TEST(TuneSpec, PenaltyMustBePositive) {
  EXPECT_EQ(error_of("diagram: pd.yaml\n" + kTunables + "objective:\n  penalty: 0\n" +
                     "  terms: [{metric: ise, scope: scope, columns: [x], ref: [r]}]\n"),
            "s.yaml:5:12: error: penalty must be > 0");
}

TEST(TuneSpec, SweepIsGridOrSamplesNotBoth) {
  EXPECT_EQ(error_with("sweep: {grid: {kp: [1]}, samples: 3, ranges: {kp: [1, 2]}}\n"),
            "s.yaml:7:8: error: a sweep is either a grid or a Monte-Carlo sample (samples, seed, ranges), "
            "not both");
}

TEST(TuneSpec, SweepRangeNeedsTwoValues) {
  EXPECT_EQ(error_with("sweep: {samples: 3, ranges: {kp: [1]}}\n"),
            "s.yaml:7:34: error: the range of 'kp' must be [lo, hi]");
}

TEST(TuneSpec, DefaultsAreThePapers) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const Spec s = load_spec(dir.write("s.yaml", "diagram: pd.yaml\n" + kTunables + kTerms));
  EXPECT_EQ(s.pso.particles, 20u);
  EXPECT_EQ(s.pso.iterations, 100u);
  EXPECT_EQ(s.pso.c1, 2.0);
  EXPECT_EQ(s.pso.c2, 2.0);
  EXPECT_EQ(s.pso.w_start, 0.9);
  EXPECT_EQ(s.pso.w_end, 0.4);
  EXPECT_EQ(s.penalty, 1e6);
  ASSERT_EQ(s.scenarios.size(), 1u);
  EXPECT_TRUE(s.scenarios[0].set.empty());
  EXPECT_EQ(s.terms[0].name, "ise_scope");
}

TEST(TuneSpec, ConstrictionBringsItsCoefficients) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const Spec s =
      load_spec(dir.write("s.yaml", "diagram: pd.yaml\n" + kTunables + kTerms +
                                        "pso: {variant: constriction, topology: ring, bounds: reflect}\n"));
  EXPECT_EQ(s.pso.variant, pso::Variant::constriction);
  EXPECT_EQ(s.pso.topology, pso::Topology::ring);
  EXPECT_EQ(s.pso.bounds, pso::BoundHandling::reflect);
  EXPECT_EQ(s.pso.c1, 2.05);
  EXPECT_EQ(s.pso.c2, 2.05);
}

TEST(TuneSpec, DuplicateTermNamesAreNumbered) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const Spec s =
      load_spec(dir.write("s.yaml", "diagram: pd.yaml\n" + kTunables +
                                        "objective:\n  terms:\n"
                                        "    - {metric: ise, scope: scope, columns: [x], ref: [r]}\n"
                                        "    - {metric: ise, scope: scope, columns: [x], ref: [1]}\n"));
  ASSERT_EQ(s.terms.size(), 2u);
  EXPECT_EQ(s.terms[0].name, "ise_scope");
  EXPECT_EQ(s.terms[1].name, "ise_scope_2");
}

}  // namespace
}  // namespace blocksim::tuning
