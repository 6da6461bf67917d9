// from_file against its source: the rows of a CSV read back exactly, linear interpolation and zero-order
// hold by hand, each extrapolation, jumps written as repeated times, the breakpoints it declares and that
// dopri5 lands on them, and a scope's CSV, MAT and HDF5 logs read back to the bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/log_options.hpp"
#include "scheduler/scope_writer.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/block_harness.hpp"
#include "tests/support/run_helpers.hpp"
#include "tests/support/temp_dir.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::TempDir;

// Rows (0, 1, 10), (0.5, 2, 20), (2, -1, 20): values that are not short decimals, to show they are read to
// the bit. Written with a unit on time and one column (so a bare name finds it).
const char* kCsv =
    "t[s],a,b[V]\n"
    "0,1,10\n"
    "0.5,0.1000000000000000055511151231257827,20\n"
    "2,-0.33333333333333331,20\n";

// A from_file block reading `csv` (written as data.csv in `dir`) with the extra parameters `more`.
testing::MadeBlock from_file(const TempDir& dir, const std::string& csv, const std::string& more = "",
                             const std::string& name = "data.csv") {
  const std::string path = dir.write(name, csv);
  return make_block("from_file", "{file: '" + path + "'" + (more.empty() ? "" : ", " + more) + "}");
}

TEST(FromFileBlock, ReadsEveryColumnButTimeExactlyAtTheRows) {
  TempDir dir;
  BlockHarness h(from_file(dir, kCsv), {});
  ASSERT_EQ(h.output_width(0), 2);
  EXPECT_EQ(h.outputs(0.0), (std::vector<double>{1, 10}));
  EXPECT_EQ(h.outputs(0.5), (std::vector<double>{0.1, 20}));
  EXPECT_EQ(h.outputs(2.0), (std::vector<double>{-1.0 / 3, 20}));
}

TEST(FromFileBlock, ColumnsChooseAndOrderTheOutputAndFindNamesWithoutTheirUnit) {
  TempDir dir;
  BlockHarness h(from_file(dir, kCsv, "columns: [b, a]"), {});
  ASSERT_EQ(h.output_width(0), 2);
  EXPECT_EQ(h.outputs(0.5), (std::vector<double>{20, 0.1}));
  BlockHarness one(from_file(dir, kCsv, "columns: a", "one.csv"), {});
  EXPECT_EQ(one.output_width(0), 1);
}

TEST(FromFileBlock, TimeColumnMayBeAnyColumn) {
  TempDir dir;
  BlockHarness h(from_file(dir, "value,time\n5,0\n7,1\n", "time_column: time"), {});
  ASSERT_EQ(h.output_width(0), 1);
  EXPECT_EQ(h.outputs(0.25)[0], 5.5);
}

TEST(FromFileBlock, LinearInterpolationIsTheHandFormula) {
  TempDir dir;
  BlockHarness h(from_file(dir, kCsv), {});
  const double a0 = 0.1, a1 = -1.0 / 3;
  for (double t : {0.6, 1.0, 1.25, 1.9}) {
    const double s = (t - 0.5) / (2 - 0.5);
    const auto& y = h.outputs(t, /*t_major=*/0.5);  // a stage of a step that starts on the row at 0.5
    EXPECT_EQ(y[0], a0 + s * (a1 - a0)) << "t = " << t;
    EXPECT_EQ(y[1], 20) << "t = " << t;
  }
  EXPECT_EQ(h.outputs(0.25)[0], 1 + 0.5 * (0.1 - 1));  // in the first segment, at a major step
  // The stage that ends a step on the next row gives that row exactly, not 0.1 + 1 * (a1 - 0.1).
  EXPECT_EQ(h.outputs(2.0, /*t_major=*/1.5)[0], a1);
}

TEST(FromFileBlock, ZohHoldsTheLastRowAtOrBeforeT) {
  TempDir dir;
  BlockHarness h(from_file(dir, kCsv, "interpolation: zoh"), {});
  EXPECT_EQ(h.outputs(0.0)[0], 1);
  EXPECT_EQ(h.outputs(0.49)[0], 1);
  EXPECT_EQ(h.outputs(0.5)[0], 0.1);
  EXPECT_EQ(h.outputs(1.99)[0], 0.1);
  EXPECT_EQ(h.outputs(2.0)[0], -1.0 / 3);
  // The level is chosen at the major step: the stage that ends a step on a row still sees the level before.
  EXPECT_EQ(h.outputs(0.5, /*t_major=*/0.25)[0], 1);
}

TEST(FromFileBlock, ExtrapolationHoldZeroAndError) {
  TempDir dir;
  const std::string late = "t,y\n1,4\n2,6\n";  // starts after t = 0
  BlockHarness hold(from_file(dir, late, "", "hold.csv"), {});
  EXPECT_EQ(hold.outputs(0.5)[0], 4);
  EXPECT_EQ(hold.outputs(3.0)[0], 6);
  BlockHarness zero(from_file(dir, late, "extrapolation: zero", "zero.csv"), {});
  EXPECT_EQ(zero.outputs(0.5)[0], 0);
  EXPECT_EQ(zero.outputs(1.0)[0], 4);
  EXPECT_EQ(zero.outputs(2.0)[0], 6);                          // the last row itself is read
  EXPECT_EQ(zero.outputs(2.0 + 1e-9, /*t_major=*/2.0)[0], 0);  // and right after it, already in its step
  BlockHarness error(from_file(dir, late, "extrapolation: error", "error.csv"), {});
  EXPECT_TRUE(std::isnan(error.outputs(0.5)[0]));
  EXPECT_EQ(error.outputs(1.5)[0], 5);
  EXPECT_EQ(error.outputs(2.0)[0], 6);
  EXPECT_TRUE(std::isnan(error.outputs(2.5)[0]));
}

// In a run, extrapolation: error stops it (exit 1 from `blocksim run`) with the block, the file and the time.
TEST(FromFileBlock, ExtrapolationErrorStopsTheRunNamingTheBlockAndTheTime) {
  TempDir dir;
  dir.write("short.csv", "t,y\n0,1\n0.5,2\n");
  const auto d = testing::load_text(dir, R"(name: d
solver: {method: rk4, t_end: 1.0, dt: 0.125}
blocks:
  - {name: src, type: from_file, params: {file: short.csv, extrapolation: error}}
  - {name: scope, type: scope}
connections: [src -> scope]
)");
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.message.rfind("block 'src': the time is past the last row of '", 0), 0u) << r.message;
  EXPECT_NE(r.message.find("short.csv' (t=0.5) and extrapolation is 'error'"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find(" at t=0.625"), std::string::npos) << r.message;  // the step after the last row
}

TEST(FromFileBlock, RepeatedTimeIsAJump) {
  TempDir dir;
  BlockHarness h(from_file(dir, "t,y\n0,0\n1,2\n1,5\n2,7\n"), {});
  EXPECT_EQ(h.outputs(0.5)[0], 1);                   // towards the left value 2
  EXPECT_EQ(h.outputs(1.0, /*t_major=*/0.5)[0], 2);  // the left limit, at the end of the step before
  EXPECT_EQ(h.outputs(1.0)[0], 5);                   // from the jump on, the right value
  EXPECT_EQ(h.outputs(1.5)[0], 6);                   // from 5 towards 7
}

TEST(FromFileBlock, AJumpAtTheFirstRowIsABreakpointUnderZoh) {
  TempDir dir;
  BlockHarness h(from_file(dir, "t,y\n0.5,1\n0.5,2\n3,2\n", "interpolation: zoh"), {});
  EXPECT_EQ(h.outputs(0.25)[0], 1);  // hold before the file: its first row
  EXPECT_EQ(h.outputs(0.5)[0], 2);
  EXPECT_EQ(h.breakpoints(10), (std::vector<double>{0.5}));
}

TEST(FromFileBlock, ASingleRowIsAConstant) {
  TempDir dir;
  BlockHarness h(from_file(dir, "t,y\n0.5,3\n", "extrapolation: hold"), {});
  EXPECT_EQ(h.outputs(0.0)[0], 3);
  EXPECT_EQ(h.outputs(9.0)[0], 3);
  EXPECT_TRUE(h.breakpoints(10).empty());
}

TEST(FromFileBlock, BreakpointsAreTheRowsWithACornerOrAJump) {
  TempDir dir;
  const std::string csv = "t,y\n0,1\n0.5,1\n1,2\n1,3\n1.5,3\n2,3\n";
  // Linear: every row in (0, t_end], a repeated time once.
  EXPECT_EQ(BlockHarness(from_file(dir, csv, "", "lin.csv"), {}).breakpoints(1.5),
            (std::vector<double>{0.5, 1, 1.5}));
  // Zoh: only where the held value changes (at 1: from 1 to 3).
  EXPECT_EQ(BlockHarness(from_file(dir, csv, "interpolation: zoh", "zoh.csv"), {}).breakpoints(10),
            (std::vector<double>{1}));
  // Zero after the end: the last row too (a jump right after it); the first only when it is after t = 0.
  EXPECT_EQ(BlockHarness(from_file(dir, csv, "interpolation: zoh, extrapolation: zero", "z.csv"), {})
                .breakpoints(10),
            (std::vector<double>{1, 2}));
  EXPECT_EQ(
      BlockHarness(
          from_file(dir, "t,y\n0.25,1\n3,1\n", "interpolation: zoh, extrapolation: zero", "late.csv"), {})
          .breakpoints(10),
      (std::vector<double>{0.25, 3}));
}

// Every row of the scope `scope` (columns t, wave, x) of `b` is that of `a`, bit for bit.
void expect_same_rows(const Context& a, const Context& b) {
  for (const char* col : {"t", "wave", "x"}) {
    const auto want = testing::column(a, "scope", col);
    const auto got = testing::column(b, "scope", col);
    ASSERT_EQ(got.size(), want.size()) << col;
    for (size_t r = 0; r < want.size(); ++r)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(got[r]), std::bit_cast<std::uint64_t>(want[r]))
          << col << " row " << r << ": " << got[r] << " != " << want[r];
  }
}

// `d` run to its end; null, with the run's message as a failure, if it fails.
std::unique_ptr<Context> run_to_end(const std::shared_ptr<const Diagram>& d) {
  auto ctx = std::make_unique<Context>(d);
  const RunResult r = simulate(*ctx, d->solver());
  if (!r.ok) {
    ADD_FAILURE() << r.message;
    return nullptr;
  }
  return ctx;
}

// The first run of the read-back tests: a sine and its integral logged by the scope `scope` (columns wave, x),
// rk4 at dt = 0.01 to t = 2 (201 rows).
std::unique_ptr<Context> run_logged_sine(const TempDir& dir) {
  return run_to_end(testing::load_text(dir, R"(name: first
solver: {method: rk4, t_end: 2.0, dt: 0.01}
blocks:
  - {name: wave, type: sine, params: {amplitude: 1.7, frequency: 3.1, phase: 0.3}}
  - {name: x, type: integrator, params: {x0: 0.2}}
  - {name: scope, type: scope, params: {labels: [wave, x], inputs: 2}}
connections: [wave -> x, wave -> scope.u1, x -> scope.u2]
)",
                                       {}, "first.yaml"));
}

// The second run: `file` (in `dir`) played back by from_file into a scope with the same labels, with `solver`.
std::unique_ptr<Context> run_read_back(const TempDir& dir, const std::string& file, const std::string& solver) {
  return run_to_end(testing::load_text(dir, "name: second\nsolver: " + solver + R"(
blocks:
  - {name: back, type: from_file, params: {file: )" + file + R"(}}
  - {name: scope, type: scope, params: {labels: [wave, x]}}
connections: [back -> scope]
)",
                                       {}, "second.yaml"));
}

// A sine logged by a scope, then read back by from_file into a second scope: at every logged row the second
// run's value is the first run's, bit for bit (the scope writes shortest round-trip numbers). The second run
// uses another solver (dopri5 lands on every row, each a breakpoint; rk4 logs at the same grid).
TEST(FromFileBlock, AScopesCsvReadBackReproducesItsRowsToTheBit) {
  TempDir dir;
  const auto ctx1 = run_logged_sine(dir);
  ASSERT_TRUE(ctx1);
  write_csv(*ctx1->log("scope"), dir.file("first.csv"));

  for (const char* solver :
       {"{method: rk4, t_end: 2.0, dt: 0.01}", "{method: dopri5, t_end: 2.0, log_dt: 0.01}"}) {
    SCOPED_TRACE(solver);
    const auto ctx2 = run_read_back(dir, "first.csv", solver);
    ASSERT_TRUE(ctx2);
    expect_same_rows(*ctx1, *ctx2);
    ASSERT_EQ(testing::column(*ctx1, "scope", "t").size(), 201u);
  }
}

// The same, through the binary logs: a scope written as MAT (v5 and v7.3) or HDF5 and played back by from_file
// gives its rows to the bit (the binary formats keep the doubles themselves).
TEST(FromFileBlock, AScopesBinaryLogReadBackReproducesItsRowsToTheBit) {
  TempDir dir;
  const auto ctx1 = run_logged_sine(dir);
  ASSERT_TRUE(ctx1);
  struct Case {
    const char* file;
    LogFormat format;
    MatVersion mat_version;
  };
  for (const Case& c : {Case{"first.h5", LogFormat::H5, MatVersion::V73},
                        Case{"first.mat", LogFormat::Mat, MatVersion::V73},
                        Case{"first_v5.mat", LogFormat::Mat, MatVersion::V5}}) {
    SCOPED_TRACE(c.file);
    ScopeLog log = *ctx1->log("scope");
    log.format = c.format;
    log.options.mat_version = c.mat_version;
    write_log(log, "scope", dir.file(c.file));
    const auto ctx2 = run_read_back(dir, c.file, "{method: dopri5, t_end: 2.0, log_dt: 0.01}");
    ASSERT_TRUE(ctx2);
    expect_same_rows(*ctx1, *ctx2);
  }
}

// A binary log's time is its column t: another time_column is refused at the parameter.
TEST(FromFileBlock, ABinaryLogsTimeIsItsColumnT) {
  TempDir dir;
  ScopeLog log;
  log.labels = {"y"};
  log.width = 1;
  log.data = {0, 1, 1, 2};
  log.format = LogFormat::H5;
  write_log(log, "scope", dir.file("y.h5"));
  try {
    make_block("from_file", "{file: '" + dir.file("y.h5") + "', time_column: time}");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("its column 't'"), std::string::npos) << e.what();
  }
  // Its other errors are at the parameter too (a binary log has no line to point at).
  try {
    make_block("from_file", "{file: '" + dir.file("y.h5") + "', columns: [z]}");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter 'columns'"), std::string::npos) << e.what();
    EXPECT_GT(e.loc().line, 0);
  }
}

// Steps at times that are no log or step times, integrated: the integral of a piecewise constant is exact on
// each step that does not straddle a jump, so with loose tolerances the result is exact only if dopri5
// lands on every jump.
TEST(FromFileBlock, Dopri5LandsOnTheBreakpoints) {
  TempDir dir;
  dir.write("steps.csv", "t,u\n0,1\n0.337,-2\n1.2345,4\n2.71,0.5\n");
  const auto d = testing::load_text(dir, R"(name: d
solver: {method: dopri5, t_end: 3.0, log_dt: 1.0, rtol: 1e-2, atol: 1e-2}
blocks:
  - {name: u, type: from_file, params: {file: steps.csv, interpolation: zoh}}
  - {name: x, type: integrator}
  - {name: scope, type: scope, params: {labels: [x]}}
connections: [u -> x, x -> scope]
)");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const double want = 1 * 0.337 - 2 * (1.2345 - 0.337) + 4 * (2.71 - 1.2345) + 0.5 * (3.0 - 2.71);
  EXPECT_NEAR(testing::column(ctx, "scope", "x").back(), want, 1e-12);
}

// The shipped example: a measured voltage's steps into a first-order lag, against the closed form.
TEST(FromFileBlock, MotorFromDataExampleMatchesTheClosedForm) {
  const auto d = Diagram::load(std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/examples/motor_from_data.yaml");
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  const auto t = testing::column(ctx, "scope", "t");
  const auto w = testing::column(ctx, "scope", "w");
  // The levels of data/motor_voltage.csv and where they start.
  const std::vector<std::pair<double, double>> steps = {{0, 0}, {0.5, 6}, {1.5, 12}, {2.5, 3}};
  double worst = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    double w_exact = 0;  // the response over each level from where the one before left it
    for (size_t k = 0; k < steps.size() && steps[k].first <= t[i]; ++k) {
      const double end = k + 1 < steps.size() ? std::min(t[i], steps[k + 1].first) : t[i];
      const double gain = 2 * steps[k].second;
      w_exact = gain + (w_exact - gain) * std::exp(-(end - steps[k].first) / 0.2);
    }
    worst = std::max(worst, std::abs(w[i] - w_exact));
  }
  EXPECT_LT(worst, 1e-7);
}

// Parameter values it refuses at the parameter (the CSV's own errors are in tests/bad_inputs/).
TEST(FromFileBlock, RefusesUnknownModes) {
  TempDir dir;
  const std::string path = dir.write("ok.csv", "t,y\n0,1\n");
  EXPECT_TRUE(testing::refused_with("from_file", "{file: '" + path + "', interpolation: cubic}", {},
                                    "must be 'linear' or 'zoh'"));
  EXPECT_TRUE(testing::refused_with("from_file", "{file: '" + path + "', extrapolation: clip}", {},
                                    "must be 'hold', 'zero' or 'error'"));
}

}  // namespace
}  // namespace blocksim
