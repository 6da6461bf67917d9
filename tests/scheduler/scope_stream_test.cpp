// Streamed scopes (RunOptions::stream_dir, what `blocksim run` does): the rows go through the writer thread
// (scheduler/scope_log_thread.hpp) to FILE.partial as the run goes, and the file is, byte for byte, both the
// one write_scopes writes from an in-memory log and the one the writer of before the thread wrote (kept below
// as reference_csv, an independent copy); a run that fails mid-way leaves FILE.partial, valid CSV up to its
// last complete row.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scheduler/csv_log_writer.hpp"
#include "scheduler/scope_writer.hpp"
#include "tests/support/run_helpers.hpp"
#include "util/csv_table.hpp"
#include "util/number_format.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

using testing::read_file;

// The CSV text of a log as the writer before the writer thread made it (scope_writer.cpp's write_csv at
// 9513a92), kept here unchanged as the reference the CSV bytes are held to: csv_cell for the labels,
// append_number for the numbers, a line per row.
std::string reference_csv(const ScopeLog& log) {
  std::string text = "t";
  for (const auto& l : log.labels) text.append(",").append(csv_cell(l));
  text += '\n';
  const size_t cols = static_cast<size_t>(log.width) + 1;
  for (size_t r = 0; r < log.rows(); ++r) {
    for (size_t c = 0; c < cols; ++c) {
      if (c) text += ',';
      append_number(text, log.data[r * cols + c]);
    }
    text += '\n';
  }
  return text;
}

// Runs `d` once in memory (written to DIR/mem) and once streamed (to DIR/stream); returns both results and
// the reference text of each in-memory log.
struct Both {
  RunResult memory, streamed;
  std::vector<WrittenScope> memory_files, streamed_files;
  std::vector<std::string> reference;
};

Both run_both(const std::shared_ptr<const Diagram>& d, const TempDir& dir, const SolverSpec& solver,
              size_t queue_rows = kDefaultLogQueueRows) {
  Both b;
  Context mem(d);
  b.memory = simulate(mem, solver);
  for (const auto& log : mem.logs()) b.reference.push_back(reference_csv(log));
  b.memory_files = write_scopes(mem, dir.file("mem"), b.memory.ok);
  Context str(d);
  RunOptions opt;
  opt.stream_dir = dir.file("stream");
  opt.log_queue_rows = queue_rows;
  b.streamed = simulate(str, solver, opt);
  for (const auto& log : str.logs()) EXPECT_EQ(log.data.size(), 0u) << "a streamed log keeps no rows";
  b.streamed_files = write_scopes(str, dir.file("stream"), b.streamed.ok);
  return b;
}

Both run_both(const std::shared_ptr<const Diagram>& d, const TempDir& dir) {
  return run_both(d, dir, d->solver());
}

void expect_same_files(const Both& b) {
  ASSERT_EQ(b.memory_files.size(), b.streamed_files.size());
  for (size_t i = 0; i < b.memory_files.size(); ++i) {
    const WrittenScope &m = b.memory_files[i], &s = b.streamed_files[i];
    EXPECT_EQ(m.rows, s.rows);
    EXPECT_EQ(m.labels, s.labels);
    EXPECT_EQ(m.last, s.last);
    const std::string mem_text = read_file(m.path), str_text = read_file(s.path);
    EXPECT_GT(mem_text.size(), 0u);
    EXPECT_TRUE(mem_text == str_text) << m.path << " and " << s.path << " differ";
    EXPECT_TRUE(str_text == b.reference.at(i)) << s.path << " differs from the reference writer's text";
  }
}

// Vector and scalar inputs, default and given labels, a file in a subfolder; more than CsvLogWriter::kBuffer
// bytes per file, so the buffer is written out many times during the run.
const char* kTwoScopes = R"(name: two
solver: {method: dopri5, t_end: 40.0, log_dt: 0.001, rtol: 1.0e-8, atol: 1.0e-10}
blocks:
  - {name: f,   type: step, params: {time: 1.0, initial: 0.0, final: 1.0}}
  - {name: net, type: sum, params: {signs: "+-"}}
  - {name: x,   type: integrator, params: {x0: [0.5, -0.25]}}
  - {name: c,   type: constant, params: {value: 3}}
  - {name: a,   type: scope}
  - {name: b,   type: scope, params: {file: sub/b.csv, labels: [x0, x1, c]}}
connections: [f -> net.u1, x -> net.u2, net -> x, x -> a.u1, c -> a.u2, x -> b.u1, c -> b.u2]
)";

TEST(ScopeStream, StreamedFileEqualsTheInMemoryOneByteForByte) {
  TempDir dir;
  const auto d = testing::load_text(dir, kTwoScopes);
  const Both b = run_both(d, dir);
  ASSERT_TRUE(b.memory.ok) << b.memory.message;
  ASSERT_TRUE(b.streamed.ok) << b.streamed.message;
  expect_same_files(b);
  EXPECT_EQ(b.streamed_files.at(0).rows, 40001u);
  EXPECT_GT(read_file(b.streamed_files.at(0).path).size(), 4 * CsvLogWriter::kBuffer);
  EXPECT_EQ(b.streamed_files.at(1).path, dir.file("stream") + "/sub/b.csv");
  EXPECT_FALSE(std::filesystem::exists(dir.file("stream") + "/sub/b.csv.partial"));
}

TEST(ScopeStream, EveryExampleDiagramStreamsTheSameBytes) {
  for (const char* name : {"mass_spring_damper", "van_der_pol", "multirate_pi"}) {
    TempDir dir;
    const auto d = Diagram::load(std::string(BLOCKSIM_SOURCE_DIR "/diagrams/examples/") + name + ".yaml");
    const Both b = run_both(d, dir);
    ASSERT_TRUE(b.streamed.ok) << name << ": " << b.streamed.message;
    expect_same_files(b);
  }
}

// Every diagram of diagrams/ that loads and has a scope (the others are tune, sweep and study specs, robot
// files, subsystems), run to at most t = 0.5 s (many runs, under AddressSanitizer too), with a small queue so
// that the rows cross many blocks: the streamed bytes are the reference writer's, for a failed run as well.
TEST(ScopeStream, EveryDiagramInTheRepositoryStreamsTheReferenceBytes) {
  namespace fs = std::filesystem;
  size_t diagrams = 0, rows = 0;
  for (const auto& entry : fs::recursive_directory_iterator(BLOCKSIM_SOURCE_DIR "/diagrams")) {
    if (entry.path().extension() != ".yaml") continue;
    std::shared_ptr<const Diagram> d;
    try {
      d = Diagram::load(entry.path().string());
    } catch (const std::exception&) {
      continue;  // not a diagram
    }
    Context probe(d);
    if (probe.logs().empty()) continue;
    SolverSpec solver = d->solver();
    solver.t_end = std::min(solver.t_end, 0.5);
    TempDir dir;
    SCOPED_TRACE(entry.path().string());
    const Both b = run_both(d, dir, solver, 64);
    EXPECT_EQ(b.memory.ok, b.streamed.ok) << b.memory.message << " / " << b.streamed.message;
    expect_same_files(b);
    ++diagrams;
    for (const auto& w : b.streamed_files) rows += w.rows;
  }
  std::printf("[ diagrams ] %zu diagrams with scopes, %zu rows streamed\n", diagrams, rows);
  EXPECT_GE(diagrams, 25u) << "the diagrams of diagrams/ no longer load?";
  EXPECT_GT(rows, 10000u);
}

// A label with a comma or a quote is one quoted header cell, in memory and streamed alike, and the CSV reader
// (metrics, plot, from_file) takes the label back.
TEST(ScopeStream, LabelsWithCommasAndQuotesAreQuotedCells) {
  TempDir dir;
  const auto d = testing::load_text(dir, R"(name: labels
solver: {method: rk4, t_end: 0.01, dt: 0.01}
blocks:
  - {name: c, type: constant, params: {value: [1, 2]}}
  - {name: s, type: scope, params: {labels: ["x,y", 'say "hi"']}}
connections: [c -> s]
)");
  const Both b = run_both(d, dir);
  ASSERT_TRUE(b.streamed.ok) << b.streamed.message;
  expect_same_files(b);
  const std::string text = read_file(b.streamed_files.at(0).path);
  EXPECT_EQ(text.substr(0, text.find('\n')), "t,\"x,y\",\"say \"\"hi\"\"\"");
  const Table t = read_csv_table(b.streamed_files.at(0).path);
  EXPECT_EQ(t.names, (std::vector<std::string>{"t", "x,y", "say \"hi\""}));
}

// At dt = 1e-5 the blow-up at t = 1 comes after 10^5 rows, many buffers' worth.
const std::string kBlowUp = testing::blow_up_diagram("1.0e-5");

TEST(ScopeStream, FailedRunLeavesAValidPartialUpToItsLastCompleteRow) {
  TempDir dir;
  const auto d = testing::load_text(dir, kBlowUp);
  std::filesystem::create_directories(dir.file("stream"));
  std::ofstream(dir.file("stream/y.csv")) << "t,y\n0,1\n";  // a complete file from an earlier run
  const Both b = run_both(d, dir);
  ASSERT_FALSE(b.streamed.ok);
  EXPECT_EQ(b.streamed.message, b.memory.message);
  ASSERT_EQ(b.streamed_files.size(), 1u);
  EXPECT_EQ(b.streamed_files[0].path, dir.file("stream") + "/y.csv.partial");
  EXPECT_EQ(read_file(dir.file("stream/y.csv")), "t,y\n0,1\n");  // the old file is kept
  expect_same_files(b);
  const std::string text = read_file(b.streamed_files[0].path);
  ASSERT_EQ(text.back(), '\n');
  const size_t rows = testing::csv_rows(text, "t,y");
  EXPECT_EQ(rows, b.streamed_files[0].rows);
  EXPECT_GT(rows, 90000u);
}

TEST(ScopeStream, UnrecordedScopesAndLaterInMemoryRunsAreUnaffected) {
  TempDir dir;
  const auto d = testing::load_text(dir, kTwoScopes);
  Context ctx(d);
  RunOptions opt;
  opt.stream_dir = dir.file("out");
  opt.scopes = {1};  // only b streams; a keeps its (empty) in-memory log
  ASSERT_TRUE(simulate(ctx, d->solver(), opt).ok);
  const auto written = write_scopes(ctx, dir.file("out"), true);
  EXPECT_EQ(read_file(written.at(0).path), "t,x.y[0],x.y[1],c.y\n");
  EXPECT_EQ(written.at(1).rows, 40001u);
  // The same Context run again without streaming records in memory.
  ASSERT_TRUE(simulate(ctx, d->solver()).ok);
  EXPECT_EQ(ctx.logs().at(0).rows(), 40001u);
  EXPECT_EQ(ctx.logs().at(1).stream, -1);
  EXPECT_EQ(ctx.log_thread(), nullptr) << "an in-memory run starts no writer thread";
}

}  // namespace
}  // namespace blocksim
