// The blocksim program as users run it: exit status, stdout, stderr and files.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/run_blocksim.hpp"

namespace blocksim {
namespace {

using testing::ProcessResult;

// blocksim with `args`, run in `cwd` (the source tree, so that diagrams/... resolves).
ProcessResult run(const std::vector<std::string>& args, const std::string& cwd = BLOCKSIM_SOURCE_DIR) {
  return testing::run_blocksim(args, testing::ProcessOptions().in(cwd));
}

TEST(Cli, RunWritesScopesAndPrintsFinalValues) {
  testing::TempDir out;
  const ProcessResult r = run({"run", "diagrams/examples/mass_spring_damper.yaml", "--out", out.path()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("position.csv: 1001 rows; final x=0.447"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out.file("position.csv")));
}

TEST(Cli, SetOverridesAndSolverOptions) {
  testing::TempDir out;
  const ProcessResult r = run({"run", "diagrams/examples/mass_spring_damper.yaml", "--set", "k=4", "--t-end",
                               "30", "--solver", "rk4", "--dt", "0.001", "--out", out.path()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto at = r.out.find("3001 rows; final x=");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(at + 19)), 0.25, 1e-3);  // static deflection 1/k, decayed by e^(-7.25)
}

TEST(Cli, InputErrorsExitWith2AndTheContractFormat) {
  testing::TempDir dir;
  dir.write("bad.yaml", "name: x\nblocks:\n  - {name: g, type: gian}\n");
  const ProcessResult r = run({"validate", "bad.yaml"}, dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "bad.yaml:3:21: error: unknown block type 'gian'");
  EXPECT_EQ(run({"run", "nothere.yaml"}).status, 2);
  EXPECT_EQ(run({"run", "diagrams/examples/mass_spring_damper.yaml", "--set", "nope=1"}).status, 2);
  EXPECT_EQ(run({"frobnicate"}).status, 2);
}

TEST(Cli, RuntimeFailureExitsWith1AndKeepsPartial) {
  testing::TempDir dir;
  dir.write("blow.yaml", R"(name: blow
solver: {method: rk4, t_end: 2.0, dt: 0.01}
blocks:
  - {name: y, type: integrator, params: {x0: 1}}
  - {name: sq, type: function, params: {expr: "u0^2"}}
  - {name: scope, type: scope, params: {file: y.csv}}
connections: [y -> sq, sq -> y, y -> scope]
)");
  const ProcessResult r = run({"run", "blow.yaml", "--out", "o"}, dir.path());
  EXPECT_EQ(r.status, 1);
  // y = 1/(1 - t) passes solver.max_magnitude (1e100) within one step of t = 1.
  EXPECT_EQ(r.err.rfind("error: block 'y' reached ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(" at t=1.0"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("o/y.csv.partial")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/y.csv")));
}

TEST(Cli, ValidateGraphAndBlocks) {
  ProcessResult r = run({"validate", "diagrams/examples/van_der_pol.yaml"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(": ok: 5 blocks"), std::string::npos) << r.out;
  r = run({"graph", "diagrams/examples/mass_spring_damper.yaml"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("digraph \"mass_spring_damper\"", 0), 0u);
  EXPECT_NE(r.out.find("  \"vel\":o0:e -> \"pos\":i0:w;\n"), std::string::npos) << r.out;
  r = run({"blocks", "gain"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("gain (math)", 0), 0u) << r.out;
  r = run({"blocks", "gian"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("did you mean 'gain'?"), std::string::npos);
  r = run({"blocks"});
  for (const char* type : {"constant",
                           "step",
                           "ramp",
                           "sine",
                           "pulse",
                           "clock",
                           "noise",
                           "gain",
                           "sum",
                           "product",
                           "mux",
                           "demux",
                           "saturation",
                           "abs",
                           "function",
                           "integrator",
                           "transfer_fcn",
                           "state_space",
                           "derivative",
                           "unit_delay",
                           "zero_order_hold",
                           "discrete_integrator",
                           "discrete_transfer_fcn",
                           "discrete_filter",
                           "discrete_state_space",
                           "discrete_zero_pole",
                           "memory",
                           "zero_pole",
                           "lookup_2d",
                           "signal_generator",
                           "chirp",
                           "scope",
                           "terminator"}) {
    EXPECT_NE(r.out.find(std::string("\n") + type + " ("), std::string::npos) << type;
  }
}

// The ports are those of a block built from the type's example, whose robot (puma560) is found next to the
// program wherever it is run from; numbered ports are one line.
TEST(Cli, BlocksListsTheDeclaredPortsFromAnyFolder) {
  testing::TempDir elsewhere;
  ProcessResult r = run({"blocks", "smc"}, elsewhere.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("  inputs:\n    ref [n (joints)]  desired joint positions q_d (rad)\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("    s [n]  the sliding variable"), std::string::npos) << r.out;
  r = run({"blocks", "sum"}, elsewhere.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("    u1…un [inherited (all equal, or 1)]  one input per sign"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("    u2 "), std::string::npos) << r.out;
}

// A program moved out of its source tree finds no robot file for the robot blocks' examples: the catalogue
// still lists every type, and says so where the ports would be.
TEST(Cli, BlocksOutsideTheSourceTreeStillListsEveryType) {
  testing::TempDir elsewhere;
  const std::string copy = elsewhere.file("blocksim");
  std::filesystem::copy_file(BLOCKSIM_BINARY, copy);
  std::filesystem::permissions(copy, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  const ProcessResult r =
      testing::run_program(copy, {"blocks"}, testing::ProcessOptions().in(elsewhere.path()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("robot_fk (robot)\n"), std::string::npos);
  EXPECT_NE(
      r.out.find("  ports: not listed, the example does not build here (block 'example', parameter 'model': "
                 "no robot file 'puma560')"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("    u1…un [inherited (all equal, or 1)]  one input per sign"), std::string::npos);
}

TEST(Cli, GraphRendersSvgThroughDot) {
  if (!testing::have_command("dot")) GTEST_SKIP() << "graphviz not installed";
  testing::TempDir dir;
  const ProcessResult r = run({"graph", "diagrams/examples/multirate_pi.yaml", "-o", dir.file("g.svg")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(testing::read_file(dir.file("g.svg")).find("<svg"), std::string::npos);
  EXPECT_EQ(r.err, "");  // dot said nothing
  const ProcessResult png = run({"graph", "diagrams/puma560/ismc.yaml", "-o", dir.file("g.png")});
  ASSERT_EQ(png.status, 0) << png.err;
  EXPECT_EQ(png.err, "");
  EXPECT_EQ(testing::read_file(dir.file("g.png")).substr(0, 8), "\x89PNG\r\n\x1a\n");
}

TEST(Cli, BlocksDescribesTheStructureTypes) {
  for (const char* type : {"subsystem", "inport", "outport"}) {
    const ProcessResult r = run({"blocks", type});
    EXPECT_EQ(r.status, 0) << type << ": " << r.err;
    EXPECT_EQ(r.out.rfind(std::string(type) + " (structure)", 0), 0u) << r.out;
  }
  const ProcessResult sub = run({"blocks", "subsystem"});
  for (const char* key : {"file", "parameters", "enable", "trigger", "while_disabled", "on_enable"})
    EXPECT_NE(sub.out.find("    " + std::string(key) + "  "), std::string::npos) << key << "\n" << sub.out;
  const ProcessResult typo = run({"blocks", "subsytem"});
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.err.find("did you mean 'subsystem'?"), std::string::npos) << typo.err;
  const ProcessResult all = run({"blocks"});
  EXPECT_NE(all.out.find("== structure ==\nsubsystem (structure)"), std::string::npos);
}

TEST(Cli, MetricsOfSeveralFilesNamesEachFile) {
  testing::TempDir dir;
  // A first-order step response sampled at 0.1 s, and one that overshoots: 1 - exp(-t), and a ramp to 1.2
  // settling back to 1.
  dir.write("a.csv", "t,x,x_ref\n0,0,1\n1,0.6321205588,1\n2,0.8646647168,1\n3,0.9502129316,1\n4,1,1\n");
  dir.write("b.csv", "t,x,x_ref\n0,0,1\n1,1.2,1\n2,1,1\n3,1,1\n4,1,1\n");
  const ProcessResult r = run({"metrics", "a.csv", "b.csv"}, dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("file,column,overshoot_pct,", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\na.csv,x,0,"), std::string::npos) << r.out;
  const auto b = r.out.find("\nb.csv,x,");
  ASSERT_NE(b, std::string::npos) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(b + 9)), 20.0, 1e-9);  // (1.2 - 1) / 1 = 20 %
  const ProcessResult one = run({"metrics", "a.csv"}, dir.path());
  EXPECT_EQ(one.out.rfind("column,overshoot_pct,", 0), 0u) << one.out;
}

TEST(Cli, ValidatePrintsTheSolverSettingsAndMarksDefaults) {
  testing::TempDir dir;
  dir.write("d.yaml", R"(name: d
solver: {method: rk4, t_end: 2.0, rtol: 1.0e-3}
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: t, type: terminator}
connections: [c -> t]
)");
  const ProcessResult r = run({"validate", "d.yaml"}, dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(
      r.out.find("solver rk4: t_end 2, dt 0.001 (default), log_dt 0.001 (= dt), zeno_events 10 (default), "
                 "zeno_span 1e-05 (default), max_magnitude 1e+100 (default)"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("d.yaml:2:41: warning: solver rk4 ignores rtol"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace blocksim
