// An I/O error of a streamed scope's writer (a full disk) stops the run: RunResult names the scope and the
// error, `blocksim run` exits 1 saying so, and FILE.partial is valid CSV up to its last complete row. Tried
// with a writer that fails on purpose, with /dev/full, and with a real file that hits the process's file
// size limit part-way through a write.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <memory>

#include "scheduler/csv_log_writer.hpp"
#include "scheduler/scope_writer.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::read_file;
using testing::TempDir;

// y' = y^2 from y(0) = 1 to t = 0.5 (it would blow up at 1): a run that succeeds, at dt = `dt`.
std::string short_blow_up(const std::string& dt) {
  std::string text = testing::blow_up_diagram(dt);
  return text.replace(text.find("t_end: 2.0"), 10, "t_end: 0.5");
}

// The CSV writer, failing as a full disk would once `rows` rows have been appended.
class FailingWriter final : public LogWriter {
 public:
  explicit FailingWriter(size_t rows) : left_(rows) {}
  void open(const std::string& path, const std::string& name,
            const std::vector<std::string>& labels) override {
    csv_.open(path, name, labels);
  }
  bool append(const double* data, size_t rows) override {
    if (rows > left_) return false;
    left_ -= rows;
    return csv_.append(data, rows);
  }
  bool flush() override { return csv_.flush(); }
  bool close() override { return csv_.close() && left_ > 0; }
  std::string error() const override { return "injected: No space left on device"; }

 private:
  size_t left_;
  CsvLogWriter csv_;
};

TEST(ScopeLogErrors, AFailingWriterStopsTheRunNamingTheScope) {
  TempDir dir;
  const auto d = testing::load_text(dir, short_blow_up("1.0e-5"));  // 50 001 rows
  Context ctx(d);
  RunOptions opt;
  opt.stream_dir = dir.file("out");
  opt.log_queue_rows = 1024;
  opt.log_writer = [](const ScopeLog&) { return std::make_unique<FailingWriter>(5000); };
  const RunResult r = simulate(ctx, d->solver(), opt);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.message.rfind("scope 'scope': injected: No space left on device (the run stopped at t=", 0), 0u)
      << r.message;
  EXPECT_EQ(r.block, "scope");
  EXPECT_LT(r.t, 0.5) << "the run went on after its writer failed";
  const auto written = write_scopes(ctx, dir.file("out"), r.ok);
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(written[0].path, dir.file("out/y.csv.partial"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/y.csv")));
  const std::string text = read_file(written[0].path);
  ASSERT_EQ(text.back(), '\n');
  const size_t rows = testing::csv_rows(text, "t,y");
  EXPECT_EQ(rows, written[0].rows);
  EXPECT_GE(rows, 4000u);
  EXPECT_LE(rows, 5000u);
}

// A real file that cannot grow past 200 kB (RLIMIT_FSIZE, as a full disk: write() takes part of a buffer,
// then fails with EFBIG): the writer cuts the file back to its last complete row.
TEST(ScopeLogErrors, ADiskThatFillsMidWriteLeavesCompleteRows) {
  TempDir dir;
  const auto d = testing::load_text(dir, short_blow_up("1.0e-5"));
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails instead of killing
  rlimit small = old;
  small.rlim_cur = 200000 + 7;  // not at a line's end
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  Context ctx(d);
  RunOptions opt;
  opt.stream_dir = dir.file("out");
  const RunResult r = simulate(ctx, d->solver(), opt);
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.message.rfind("scope 'scope': cannot write '" + dir.file("out/y.csv.partial") + "': ", 0), 0u)
      << r.message;
  const auto written = write_scopes(ctx, dir.file("out"), r.ok);
  const std::string text = read_file(dir.file("out/y.csv.partial"));
  EXPECT_LE(text.size(), 200000u);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the file ends inside a row";
  const size_t rows = testing::csv_rows(text, "t,y");
  EXPECT_EQ(rows, written.at(0).rows);
  EXPECT_GT(rows, 1000u);
}

// /dev/full as the scope's file, both in the run's middle (many rows) and at its end (the last rows are
// written when the file closes).
TEST(ScopeLogErrors, DevFullStopsTheRun) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const char* dt : {"1.0e-5", "0.01"}) {
    TempDir dir;
    const auto d = testing::load_text(dir, short_blow_up(dt));
    std::filesystem::create_directories(dir.file("out"));
    std::filesystem::create_symlink("/dev/full", dir.file("out/y.csv.partial"));
    Context ctx(d);
    RunOptions opt;
    opt.stream_dir = dir.file("out");
    const RunResult r = simulate(ctx, d->solver(), opt);
    ASSERT_FALSE(r.ok) << dt;
    // Many rows: the run stops after the failed write-out; a few: they are written when the file closes.
    const std::string why = "scope 'scope': cannot write '" + dir.file("out/y.csv.partial") +
                            "': No space left on device (";
    EXPECT_EQ(r.message.rfind(why, 0), 0u) << r.message;
    EXPECT_NE(r.message.find(std::string(dt) == "0.01" ? "writing the last rows at t=0.5)" : "stopped at t="),
              std::string::npos)
        << r.message;
    EXPECT_EQ(r.block, "scope");
    const auto written = write_scopes(ctx, dir.file("out"), r.ok);
    EXPECT_EQ(written.at(0).rows, 0u);
    EXPECT_FALSE(std::filesystem::exists(dir.file("out/y.csv")));
  }
}

TEST(ScopeLogErrors, BlocksimRunExitsOneNamingTheScopeAndTheError) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TempDir dir;
  dir.write("d.yaml", short_blow_up("1.0e-5"));
  std::filesystem::create_directories(dir.file("out"));
  std::filesystem::create_symlink("/dev/full", dir.file("out/y.csv.partial"));
  const auto p = testing::run_blocksim({"run", dir.file("d.yaml"), "--out", dir.file("out")});
  EXPECT_EQ(p.status, 1) << p.err;
  EXPECT_NE(p.err.find("error: scope 'scope': cannot write '" + dir.file("out/y.csv.partial") +
                       "': No space left on device (the run stopped at t="),
            std::string::npos)
      << p.err;
  EXPECT_NE(p.err.find("note: kept " + dir.file("out/y.csv.partial") + " (0 complete rows)"),
            std::string::npos)
      << p.err;
}

// The queue's setting is checked like every command-line input (exit 2); --no-scopes writes nothing.
TEST(ScopeLogErrors, TheQueueSettingIsCheckedAndNoScopesWritesNothing) {
  TempDir dir;
  dir.write("d.yaml", short_blow_up("0.01"));
  const auto bad =
      testing::run_blocksim({"run", dir.file("d.yaml"), "--out", dir.file("out"), "--log-queue-rows", "1"});
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("--log-queue-rows"), std::string::npos) << bad.err;
  const auto none =
      testing::run_blocksim({"run", dir.file("d.yaml"), "--out", dir.file("out"), "--no-scopes"});
  EXPECT_EQ(none.status, 0) << none.err;
  EXPECT_EQ(none.out, "(--no-scopes: nothing written)\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/y.csv")));
  const auto small = testing::run_blocksim(
      {"run", dir.file("d.yaml"), "--out", dir.file("out"), "--log-queue-rows", "2", "-q"});
  EXPECT_EQ(small.status, 0) << small.err;
  EXPECT_EQ(testing::csv_rows(read_file(dir.file("out/y.csv")), "t,y"), 51u);
}

}  // namespace
}  // namespace blocksim
