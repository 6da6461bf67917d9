// Runtime faults: NaN/Inf stops the run naming the block and the time; scope files are written as
// FILE.partial and renamed only when the run succeeded, so an existing complete file is never replaced by a
// broken one, and the partial file is valid CSV up to its last complete row.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "scheduler/scope_writer.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

const std::string kBlowUp = testing::blow_up_diagram("0.01");

using testing::read_file;

TEST(RunFaults, NanStopsTheRunNamingBlockAndTime) {
  TempDir dir;
  auto d = testing::load_text(dir, kBlowUp);
  Context ctx(d);
  // Without a magnitude limit (the largest double), y is still finite when its square overflows: the
  // function block is the first to produce Inf.
  SolverSpec solver = d->solver();
  solver.max_magnitude = std::numeric_limits<double>::max();
  const RunResult r = simulate(ctx, solver);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.block, "sq");
  EXPECT_NE(r.message.find("block 'sq' produced Inf at t="), std::string::npos) << r.message;
  EXPECT_GT(r.t, 0.9);
  EXPECT_LT(r.t, 1.1);
}

TEST(RunFaults, FailedRunLeavesValidPartialAndKeepsTheOldFile) {
  TempDir dir;
  auto d = testing::load_text(dir, kBlowUp);
  const std::string out = dir.file("out");
  std::filesystem::create_directories(out);
  std::ofstream(out + "/y.csv") << "t,y\n0,1\n";  // a complete file from an earlier run
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_FALSE(r.ok);
  const auto written = write_scopes(ctx, out, r.ok);
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(written[0].path, out + "/y.csv.partial");
  EXPECT_EQ(read_file(out + "/y.csv"), "t,y\n0,1\n");
  const size_t rows = testing::csv_rows(read_file(out + "/y.csv.partial"), "t,y");
  EXPECT_EQ(rows, written[0].rows);
  EXPECT_GT(rows, 50u);
}

TEST(RunFaults, SuccessfulRunReplacesTheFileAtomically) {
  TempDir dir;
  auto d = testing::load_text(
      dir, std::string(kBlowUp).replace(std::string(kBlowUp).find("t_end: 2.0"), 10, "t_end: 0.5"));
  const std::string out = dir.file("out");
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_TRUE(r.ok) << r.message;
  write_scopes(ctx, out, r.ok);
  EXPECT_TRUE(std::filesystem::exists(out + "/y.csv"));
  EXPECT_FALSE(std::filesystem::exists(out + "/y.csv.partial"));
  const std::string text = read_file(out + "/y.csv");
  EXPECT_EQ(text.substr(0, 8), "t,y\n0,1\n");
  const std::string last = text.substr(text.rfind("\n", text.size() - 2) + 1);
  EXPECT_EQ(last.substr(0, 4), "0.5,");
  EXPECT_NEAR(std::stod(last.substr(4)), 2.0, 1e-6);  // y(0.5) = 1/(1 - 0.5)
}

TEST(RunFaults, DefaultScopeLabelsNameTheSourceSignal) {
  TempDir dir;
  auto d = testing::load_text(dir, R"(name: lab
solver: {method: euler, t_end: 0, dt: 0.1}
blocks:
  - {name: c, type: constant, params: {value: [1, 2]}}
  - {name: k, type: constant, params: {value: 3}}
  - {name: scope, type: scope}
connections: [c -> scope.u1, k -> scope.u2]
)");
  Context ctx(d);
  EXPECT_EQ(ctx.logs().at(0).labels, (std::vector<std::string>{"c.y[0]", "c.y[1]", "k.y"}));
}

}  // namespace
}  // namespace blocksim
