// The writer thread of streamed scopes (scheduler/scope_log_thread.hpp): every row reaches its writer, in
// order, however slow the writer (the simulation waits for it, never drops a row); the queue's memory is what
// its setting says, whatever the number of rows; a run without streams starts no thread.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "scheduler/csv_log_writer.hpp"
#include "scheduler/scope_log_thread.hpp"
#include "scheduler/scope_writer.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::read_file;
using testing::TempDir;

// Keeps every row appended to it (on the writer thread; read after finish()).
class KeepingWriter final : public LogWriter {
 public:
  explicit KeepingWriter(std::vector<double>& rows, size_t columns) : rows_(rows), columns_(columns) {}
  void open(const std::string&, const std::string&, const std::vector<std::string>&) override {}
  bool append(const double* data, size_t rows) override {
    rows_.insert(rows_.end(), data, data + rows * columns_);
    return true;
  }
  bool flush() override { return true; }
  bool close() override { return true; }
  std::string error() const override { return ""; }

 private:
  std::vector<double>& rows_;
  size_t columns_;
};

// A writer slower than any simulation: every append sleeps first, then goes to the real CSV writer.
class SlowWriter final : public LogWriter {
 public:
  explicit SlowWriter(std::chrono::microseconds delay) : delay_(delay) {}
  void open(const std::string& path, const std::string& name,
            const std::vector<std::string>& labels) override {
    csv_.open(path, name, labels);
  }
  bool append(const double* data, size_t rows) override {
    std::this_thread::sleep_for(delay_);
    return csv_.append(data, rows);
  }
  bool flush() override { return csv_.flush(); }
  bool close() override { return csv_.close(); }
  std::string error() const override { return csv_.error(); }

 private:
  std::chrono::microseconds delay_;
  CsvLogWriter csv_;
};

TEST(ScopeLogThread, EveryRowReachesItsWriterInOrder) {
  std::vector<double> got_a, got_b;
  std::vector<ScopeLogThread::Scope> scopes(2);
  scopes[0] = {"a", "a.csv", 2, std::make_unique<KeepingWriter>(got_a, 2)};
  scopes[1] = {"b", "b.csv", 3, std::make_unique<KeepingWriter>(got_b, 3)};
  ScopeLogThread t(std::move(scopes), 10);  // 8 blocks of 1 row: a hand-over per row
  EXPECT_EQ(t.blocks_per_scope(), 8u);
  EXPECT_EQ(t.rows_per_block(), 1u);
  std::vector<double> want_a, want_b;
  for (int i = 0; i < 1000; ++i) {
    const double r = i;
    double* a = t.row(0);
    a[0] = r, a[1] = -r;
    t.commit_row(0);
    want_a.insert(want_a.end(), {r, -r});
    if (i % 3 == 0) {
      double* b = t.row(1);
      b[0] = r, b[1] = r / 2, b[2] = r * 2;
      t.commit_row(1);
      want_b.insert(want_b.end(), {r, r / 2, r * 2});
    }
  }
  t.finish();
  EXPECT_EQ(got_a, want_a);
  EXPECT_EQ(got_b, want_b);
  EXPECT_EQ(t.rows(0), 1000u);
  EXPECT_EQ(t.rows(1), 334u);
  EXPECT_EQ(t.last_row(0)[0], 999.0);
  EXPECT_EQ(t.last_row(1)[0], 999.0);
  EXPECT_EQ(t.error(0), "");
  EXPECT_FALSE(t.failed());
}

// A ring of more than 2 MiB (mapped in huge pages where the kernel allows it) shared by scopes of different
// widths: each scope's rows reach its writer whole and in order, none written over by another scope's.
TEST(ScopeLogThread, ScopesShareALargeRingWithoutOverlap) {
  const size_t widths[3] = {2, 3, 13};
  std::vector<double> got[3], want[3];
  std::vector<ScopeLogThread::Scope> scopes(3);
  for (size_t k = 0; k < 3; ++k)
    scopes[k] = {"s", "s.csv", widths[k], std::make_unique<KeepingWriter>(got[k], widths[k])};
  ScopeLogThread t(std::move(scopes), kDefaultLogQueueRows);
  ASSERT_GT(t.queued_doubles() * sizeof(double), size_t{2} << 20);
  const size_t rows = 3 * kDefaultLogQueueRows + 5;  // around the ring three times and a part
  for (size_t i = 0; i < rows; ++i) {
    for (size_t k = 0; k < 3; ++k) {
      double* r = t.row(k);
      for (size_t c = 0; c < widths[k]; ++c) {
        r[c] = static_cast<double>(i) * 100 + static_cast<double>(k * 20 + c);
        want[k].push_back(r[c]);
      }
      t.commit_row(k);
    }
  }
  t.finish();
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(got[k].size(), rows * widths[k]) << k;
    EXPECT_EQ(got[k], want[k]) << k;
  }
  EXPECT_FALSE(t.failed());
}

// The queue holds at most the rows its setting says, in memory allocated once, for a run of any length.
TEST(ScopeLogThread, TheQueueMemoryIsBoundedByItsSetting) {
  for (const size_t queue_rows : {size_t{2}, size_t{7}, size_t{64}, size_t{1000}, kDefaultLogQueueRows}) {
    std::vector<double> got;
    std::vector<ScopeLogThread::Scope> scopes(1);
    scopes[0] = {"s", "s.csv", 4, std::make_unique<KeepingWriter>(got, 4)};
    ScopeLogThread t(std::move(scopes), queue_rows);
    const size_t bound = queue_rows * 4;  // doubles: rows x columns
    const size_t before = t.queued_doubles();
    EXPECT_LE(before, bound) << queue_rows;
    EXPECT_GE(before, bound / 2) << queue_rows;  // and it is the setting's order, not far less
    EXPECT_EQ(before, t.blocks_per_scope() * t.rows_per_block() * 4);
    const size_t rows = 20 * queue_rows + 3;
    for (size_t i = 0; i < rows; ++i) {
      double* r = t.row(0);
      r[0] = static_cast<double>(i), r[1] = r[2] = r[3] = 0;
      t.commit_row(0);
    }
    t.finish();
    EXPECT_EQ(t.queued_doubles(), before);
    EXPECT_EQ(got.size(), rows * 4);
  }
}

const char* kSine = R"(name: sine
solver: {method: rk4, t_end: 4.0, dt: 0.001}
blocks:
  - {name: s, type: sine, params: {frequency: 3}}
  - {name: x, type: integrator, params: {x0: 0.5}}
  - {name: a, type: scope, params: {labels: [s, x]}}
  - {name: b, type: scope}
connections: [s -> x, s -> a.u1, x -> a.u2, x -> b]
)";

// A writer that sleeps before every block, far slower than the run: the simulation waits at full queues and
// the files hold every row, the same bytes as a run's in memory.
TEST(ScopeLogThread, ASlowWriterMakesTheRunWaitAndLosesNoRow) {
  TempDir dir;
  const auto d = testing::load_text(dir, kSine);
  Context mem(d);
  ASSERT_TRUE(simulate(mem, d->solver()).ok);
  const auto want = write_scopes(mem, dir.file("mem"), true);

  Context ctx(d);
  RunOptions opt;
  opt.stream_dir = dir.file("out");
  opt.log_queue_rows = 256;  // 8 blocks of 32 rows
  opt.log_writer = [](const ScopeLog&) {
    return std::make_unique<SlowWriter>(std::chrono::microseconds(300));
  };
  const RunResult r = simulate(ctx, d->solver(), opt);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(r.log_waits, 10) << "the simulation never waited for the slow writer";
  const auto got = write_scopes(ctx, dir.file("out"), true);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].rows, 4001u);
    EXPECT_EQ(got[i].rows, want[i].rows);
    EXPECT_EQ(got[i].last, want[i].last);
    EXPECT_TRUE(read_file(got[i].path) == read_file(want[i].path)) << got[i].path;
  }
}

// Tunings and sweeps record in memory: no stream, so no writer thread at all.
TEST(ScopeLogThread, AnInMemoryRunStartsNoThread) {
  TempDir dir;
  const auto d = testing::load_text(dir, kSine);
  Context ctx(d);
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  EXPECT_EQ(ctx.log_thread(), nullptr);
  EXPECT_EQ(ctx.logs().at(0).rows(), 4001u);
  RunOptions none;
  none.record = false;
  none.stream_dir = dir.file("out");  // ignored: nothing is recorded
  ASSERT_TRUE(simulate(ctx, d->solver(), none).ok);
  EXPECT_EQ(ctx.log_thread(), nullptr);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

}  // namespace
}  // namespace blocksim
