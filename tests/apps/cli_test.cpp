// The blocksim program as users run it: exit status, stdout, stderr and files.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

Result run(const std::string& args, const std::string& cwd = BLOCKSIM_SOURCE_DIR) {
  testing::TempDir tmp;
  const std::string err_file = tmp.file("stderr");
  const std::string cmd = "cd '" + cwd + "' && '" + std::string(BLOCKSIM_BINARY) + "' " + args + " 2>'" + err_file + "'";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int rc = pclose(p);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

TEST(Cli, RunWritesScopesAndPrintsFinalValues) {
  testing::TempDir out;
  const Result r = run("run diagrams/examples/mass_spring_damper.yaml --out " + out.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("position.csv: 1001 rows; final x=0.447"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out.file("position.csv")));
}

TEST(Cli, SetOverridesAndSolverOptions) {
  testing::TempDir out;
  const Result r = run("run diagrams/examples/mass_spring_damper.yaml --set k=4 --t-end 30 --solver rk4 --dt 0.001 --out " + out.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto at = r.out.find("3001 rows; final x=");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(at + 19)), 0.25, 1e-3);  // static deflection 1/k, decayed by e^(-7.25)
}

TEST(Cli, InputErrorsExitWith2AndTheContractFormat) {
  testing::TempDir dir;
  dir.write("bad.yaml", "name: x\nblocks:\n  - {name: g, type: gian}\n");
  const Result r = run("validate bad.yaml", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "bad.yaml:3:21: error: unknown block type 'gian'");
  EXPECT_EQ(run("run nothere.yaml").status, 2);
  EXPECT_EQ(run("run diagrams/examples/mass_spring_damper.yaml --set nope=1").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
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
  const Result r = run("run blow.yaml --out o", dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("error: block 'sq' produced Inf at t=1.0", 0), 0u) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("o/y.csv.partial")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/y.csv")));
}

TEST(Cli, ValidateGraphAndBlocks) {
  Result r = run("validate diagrams/examples/van_der_pol.yaml");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(": ok: 5 blocks"), std::string::npos) << r.out;
  r = run("graph diagrams/examples/mass_spring_damper.yaml");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("digraph \"mass_spring_damper\"", 0), 0u);
  EXPECT_NE(r.out.find("\"vel\" -> \"pos\" [label=\"y→u [1]\"]"), std::string::npos) << r.out;
  r = run("blocks gain");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("gain (math)", 0), 0u) << r.out;
  r = run("blocks gian");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("did you mean 'gain'?"), std::string::npos);
  r = run("blocks");
  for (const char* type : {"constant", "step", "ramp", "sine", "pulse", "clock", "noise", "gain", "sum", "product", "mux",
                           "demux", "saturation", "abs", "function", "integrator", "transfer_fcn", "state_space",
                           "derivative", "unit_delay", "zero_order_hold", "discrete_integrator", "scope", "terminator"}) {
    EXPECT_NE(r.out.find(std::string("\n") + type + " ("), std::string::npos) << type;
  }
}

TEST(Cli, GraphRendersSvgThroughDot) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz not installed";
  testing::TempDir dir;
  const Result r = run("graph diagrams/examples/multirate_pi.yaml -o " + dir.file("g.svg"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(dir.file("g.svg"));
  std::string text((std::istreambuf_iterator<char>(f)), {});
  EXPECT_NE(text.find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace blocksim
