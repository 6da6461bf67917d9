// Every input error of the diagram loader and compiler: FILE:LINE:COL, the message, the "did you mean" note.
#include <gtest/gtest.h>

#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

// Loads `text` as a diagram and returns the formatted error ("" if it loaded).
std::string error_of(const std::string& text, const ParameterSet& set = {}) {
  TempDir dir;
  const std::string path = dir.write("d.yaml", text);
  return dir.relative(testing::error_text([&] {
    auto d = Diagram::load(path, set);
    check_solver(*d, d->solver());
  }));
}

const char* kGood = R"(name: ok
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: src, type: constant, params: {value: 1.0}}
  - {name: g, type: gain, params: {k: 2.0}}
  - {name: out, type: terminator}
connections:
  - src -> g
  - g -> out
)";

TEST(LoaderErrors, GoodDiagramLoads) {
  EXPECT_EQ(error_of(kGood), "");
}

TEST(LoaderErrors, MalformedYamlPointsAtTheLine) {
  const std::string e = error_of("name: x\nblocks: [ {name: a, type: gain\n");
  EXPECT_EQ(e.rfind("d.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("error: malformed YAML"), std::string::npos) << e;
}

TEST(LoaderErrors, TabsInIndentation) {
  EXPECT_EQ(error_of("name: x\nblocks:\n\t- {name: a, type: gain}\n"),
            "d.yaml:3:1: error: tab character in indentation (YAML indents with spaces)");
}

TEST(LoaderErrors, EmptyFile) {
  EXPECT_EQ(error_of(""), "d.yaml:1:1: error: the file is empty");
}

TEST(LoaderErrors, DuplicateKey) {
  EXPECT_EQ(error_of("name: x\nname: y\nblocks: []\n"), "d.yaml:2:1: error: duplicate key 'name'");
}

TEST(LoaderErrors, UnknownTopLevelKeyWithSuggestion) {
  EXPECT_EQ(error_of("name: x\nblokcs: []\n"),
            "d.yaml:2:1: error: unknown key 'blokcs' in a diagram\nd.yaml:2:1: note: did you mean 'blocks'?");
}

TEST(LoaderErrors, UnknownTypeWithSuggestion) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: g, type: gian, params: {k: 1}}
)");
  EXPECT_EQ(e,
            "d.yaml:3:21: error: unknown block type 'gian'\nd.yaml:3:21: note: did you mean 'gain'?\n"
            "d.yaml:3:21: note: `blocksim blocks` lists every block type");
}

TEST(LoaderErrors, UnknownParameterWithSuggestion) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: g, type: gain, params: {kk: 1}}
)");
  EXPECT_EQ(e.substr(0, e.find('\n')), "d.yaml:3:36: error: block 'g' of type 'gain' has no parameter 'kk'");
  EXPECT_NE(e.find("note: did you mean 'k'?"), std::string::npos) << e;
}

TEST(LoaderErrors, WrongValueType) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: s, type: step, params: {time: "soon"}}
)");
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "d.yaml:3:42: error: cannot evaluate 'soon': Unexpected token \"soon\" found at position 0.");
}

TEST(LoaderErrors, ScalarWhereAMatrixGoesIsShapeChecked) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: s, type: pulse, params: {period: [1, 2]}}
  - {name: t, type: terminator}
connections: [s -> t]
)");
  EXPECT_EQ(e, "d.yaml:3:45: error: block 's', parameter 'period': expected one number, got 2");
}

TEST(LoaderErrors, NonFiniteNumber) {
  EXPECT_EQ(error_of("name: x\nblocks:\n  - {name: g, type: gain, params: {k: .inf}}\n"),
            "d.yaml:3:39: error: '.inf' is not a finite number");
}

TEST(LoaderErrors, MissingRequiredParameter) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: f, type: function}
  - {name: c, type: constant, params: {value: 1}}
connections: [c -> f]
)");
  EXPECT_NE(e.find("d.yaml:3:5: error: block 'f' of type 'function' needs parameter 'expr'"),
            std::string::npos)
      << e;
}

TEST(LoaderErrors, UnknownBlockInConnection) {
  const std::string e = error_of(std::string(kGood) + "  - gg -> out\n");
  EXPECT_EQ(e, "d.yaml:10:5: error: no block named 'gg'\nd.yaml:10:5: note: did you mean 'g'?");
}

TEST(LoaderErrors, UnknownPort) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: s, type: sum, params: {signs: "++"}}
  - {name: t, type: terminator}
connections: [c -> s.u1, c -> s.u3, s -> t]
)");
  EXPECT_EQ(e.substr(0, e.find('\n')), "d.yaml:6:26: error: block 's' has no input port 'u3'");
  EXPECT_NE(e.find("its inputs are: u1, u2"), std::string::npos) << e;
}

TEST(LoaderErrors, UnconnectedInput) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: s, type: sum, params: {signs: "++"}}
  - {name: t, type: terminator}
connections: [c -> s.u1, s -> t]
)");
  EXPECT_EQ(e, "d.yaml:4:5: error: input 'u2' of block 's' is not connected");
}

TEST(LoaderErrors, InputConnectedTwice) {
  const std::string e = error_of(std::string(kGood) + "  - src -> out\n");
  EXPECT_EQ(e.substr(0, e.find('\n')), "d.yaml:10:5: error: input 'u' of block 'out' is already connected");
}

TEST(LoaderErrors, DuplicateBlockName) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: a, type: constant, params: {value: 1}}
  - {name: a, type: terminator}
)");
  EXPECT_EQ(e,
            "d.yaml:4:12: error: duplicate block name 'a'\nd.yaml:4:12: note: first defined at d.yaml:3:5");
}

TEST(LoaderErrors, WidthMismatchNamesTheBlock) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: a, type: constant, params: {value: [1, 2]}}
  - {name: b, type: constant, params: {value: [1, 2, 3]}}
  - {name: s, type: sum, params: {signs: "++"}}
  - {name: t, type: terminator}
connections: [a -> s.u1, b -> s.u2, s -> t]
)");
  EXPECT_NE(e.find("error:"), std::string::npos);
  EXPECT_NE(e.find("'s'"), std::string::npos) << e;
}

TEST(LoaderErrors, AlgebraicLoopListsTheBlocksInOrder) {
  const std::string e = error_of(R"(name: loop
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: s, type: sum, params: {signs: "+-"}}
  - {name: g1, type: gain, params: {k: 2}}
  - {name: g2, type: gain, params: {k: 3}}
connections: [c -> s.u1, s -> g1, g1 -> g2, g2 -> s.u2]
)");
  EXPECT_EQ(e.substr(0, e.find('\n')), "d.yaml:4:5: error: algebraic loop: s -> g1 -> g2 -> s");
}

TEST(LoaderErrors, SelfLoop) {
  const std::string e = error_of(R"(name: loop
blocks:
  - {name: g, type: gain, params: {k: 2}}
connections: [g -> g]
)");
  EXPECT_EQ(e.substr(0, e.find('\n')), "d.yaml:3:5: error: algebraic loop: g -> g");
}

TEST(LoaderErrors, LoopThroughAnIntegratorIsFine) {
  EXPECT_EQ(error_of(R"(name: ok
blocks:
  - {name: i, type: integrator, params: {x0: 1}}
  - {name: g, type: gain, params: {k: -1}}
connections: [i -> g, g -> i]
)"),
            "");
}

TEST(LoaderErrors, SolverSettings) {
  auto with = [](const std::string& solver) {
    return error_of("name: x\nsolver: " + solver +
                    "\nblocks:\n  - {name: c, type: constant, params: {value: 1}}\n");
  };
  EXPECT_EQ(with("{dt: 0}"), "d.yaml:2:14: error: solver dt must be > 0, got 0");
  EXPECT_EQ(with("{dt: -1}"), "d.yaml:2:14: error: solver dt must be > 0, got -1");
  EXPECT_EQ(with("{t_end: -1}"), "d.yaml:2:17: error: solver t_end must be >= 0, got -1");
  EXPECT_EQ(with("{t_end: 1e6, dt: 1e-6}"),
            "d.yaml:2:26: error: t_end/dt asks for 1e+12 steps; the limit is 10^9\n"
            "d.yaml:2:26: note: use a larger dt, or a variable-step solver (dopri5, bdf)");
  EXPECT_EQ(with("{method: rk5}").substr(0, 48), "d.yaml:2:18: error: unknown solver method 'rk5'\n");
  EXPECT_EQ(with("{dt: 0.01, log_dt: 0.015}"),
            "d.yaml:2:28: error: log_dt (0.015) must be a whole multiple of dt (0.01) for the fixed-step "
            "solver rk4");
}

TEST(LoaderErrors, DiscretePeriodMustFitTheFixedStep) {
  const std::string e = error_of(R"(name: x
solver: {method: rk4, dt: 0.01}
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: h, type: zero_order_hold, sample_time: 0.015}
  - {name: t, type: terminator}
connections: [c -> h, h -> t]
)");
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "d.yaml:5:51: error: block 'h': sample time 0.015 is not a multiple of the solver step dt=0.01");
}

TEST(LoaderErrors, DiscreteBlockNeedsSampleTime) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: h, type: zero_order_hold}
  - {name: t, type: terminator}
connections: [c -> h, h -> t]
)");
  EXPECT_EQ(
      e,
      "d.yaml:4:5: error: block 'h' of type 'zero_order_hold' needs a sample_time (its period in seconds)");
}

TEST(LoaderErrors, MissingSubsystemFile) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: p, type: subsystem, params: {file: nothere.yaml}}
)");
  EXPECT_NE(e.find("d.yaml:3:47: error: subsystem file '"), std::string::npos) << e;
  EXPECT_NE(e.find("nothere.yaml' does not exist"), std::string::npos) << e;
}

TEST(LoaderErrors, RecursiveSubsystem) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: p, type: subsystem, params: {file: d.yaml}}
)");
  EXPECT_NE(e.find("which is already being included: recursive subsystems"), std::string::npos) << e;
}

TEST(LoaderErrors, UnknownSetTarget) {
  ParameterSet set = ParameterSet::from_set_args({"g.kk=3"});
  const std::string e = error_of(kGood, set);
  EXPECT_EQ(e,
            "--set g.kk=3: error: block 'g' of type 'gain' has no parameter 'kk'\n--set g.kk=3: note: did "
            "you mean 'k'?");
  set = ParameterSet::from_set_args({"gg.k=3"});
  EXPECT_EQ(
      error_of(kGood, set),
      "--set gg.k=3: error: no block named 'gg' in diagram 'ok'\n--set gg.k=3: note: did you mean 'g'?");
}

TEST(LoaderErrors, UnknownDiagramParameterInExpression) {
  const std::string e = error_of(R"(name: x
parameters: {mass: 2}
blocks:
  - {name: g, type: gain, params: {k: "1/$mas"}}
  - {name: c, type: constant, params: {value: 1}}
  - {name: t, type: terminator}
connections: [c -> g, g -> t]
)");
  EXPECT_EQ(e,
            "d.yaml:4:39: error: unknown diagram parameter '$mas'\nd.yaml:4:39: note: did you mean '$mass'?");
}

TEST(LoaderErrors, UnconnectedOutputIsAWarningNotAnError) {
  TempDir dir;
  const std::string path = dir.write("d.yaml", R"(name: x
blocks:
  - {name: c, type: constant, params: {value: 1}}
)");
  auto d = Diagram::load(path);
  ASSERT_EQ(d->warnings().size(), 1u);
  EXPECT_NE(d->warnings()[0].find("warning: output 'y' of block 'c' is not connected to anything"),
            std::string::npos);
}

TEST(LoaderErrors, SuggestionsIgnoreCaseAndPreferTheSameCase) {
  const std::string e = error_of(R"(name: x
parameters: {kp: 1, Ke: 2}
blocks:
  - {name: g, type: gain, params: {k: "$Kp"}}
  - {name: c, type: constant, params: {value: 1}}
  - {name: t, type: terminator}
connections: [c -> g, g -> t]
)");
  EXPECT_NE(e.find("unknown diagram parameter '$Kp'"), std::string::npos) << e;
  EXPECT_NE(e.find("note: did you mean '$kp'?"), std::string::npos) << e;
  // Both at distance 1 when case is ignored; the one that also matches in case wins.
  EXPECT_EQ(closest_match("gian", {"Gain", "gain"}), "gain");
  EXPECT_EQ(closest_match("GAIN", {"gain", "rain"}), "gain");
}

TEST(LoaderErrors, ATextParameterGivenAListNamesTheBlockAndParameter) {
  const std::string e = error_of(R"(name: x
blocks:
  - {name: s, type: sum, params: {signs: [1, -1]}}
  - {name: c, type: constant, params: {value: 1}}
  - {name: t, type: terminator}
connections: [c -> s.u1, c -> s.u2, s -> t]
)");
  EXPECT_EQ(e.substr(0, e.find('\n')),
            "d.yaml:3:42: error: block 's', parameter 'signs': expected text, got a list")
      << e;
  EXPECT_NE(e.find("note: 'signs' is one text: "), std::string::npos) << e;
}

TEST(LoaderErrors, SolverKeysTheMethodIgnoresAreWarnings) {
  TempDir dir;
  auto d = Diagram::load(dir.write("d.yaml", R"(name: x
solver: {method: euler, t_end: 1.0, dt: 0.01, atol: 1.0e-3, event_tol: 1.0e-12}
blocks:
  - {name: i, type: integrator, atol: 1.0e-4}
  - {name: c, type: constant, params: {value: 1}}
  - {name: t, type: terminator}
connections: [c -> i, i -> t]
)"));
  std::string all;
  for (const auto& w : d->warnings()) all += dir.relative(w) + "\n";
  EXPECT_NE(
      all.find("d.yaml:2:53: warning: solver euler ignores atol (it applies to the variable-step solvers "
               "dopri5, bdf and adams; euler takes steps of dt)"),
      std::string::npos)
      << all;
  EXPECT_NE(all.find("warning: solver euler ignores event_tol"), std::string::npos) << all;
  EXPECT_NE(all.find("d.yaml:4:39: warning: solver euler ignores the atol of block 'i'"), std::string::npos)
      << all;
  auto v = Diagram::load(dir.write("v.yaml", R"(name: x
solver: {method: dopri5, t_end: 1.0, atol: 1.0e-3}
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: t, type: terminator}
connections: [c -> t]
)"));
  EXPECT_TRUE(v->warnings().empty());
}

TEST(LoaderErrors, MaxMagnitudeMustBePositive) {
  const std::string e = error_of(R"(name: x
solver: {method: rk4, t_end: 1.0, max_magnitude: 0}
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: t, type: terminator}
connections: [c -> t]
)");
  EXPECT_EQ(e, "d.yaml:2:50: error: solver max_magnitude must be > 0, got 0");
}

}  // namespace
}  // namespace blocksim
