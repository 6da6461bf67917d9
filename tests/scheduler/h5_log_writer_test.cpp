// The h5 scope log: h5py (an independent reader) finds the CSV of the same run in it to the bit, labels
// included; chunks of any size append; a writer killed with SIGKILL leaves a file readable up to its last
// flushed chunk.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>

#include "scheduler/h5_growing.hpp"
#include "scheduler/h5_log_writer.hpp"
#include "logio/log_reader.hpp"
#include "tests/scheduler/log_format_helpers.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

// The python side of the comparison: every value of the CSV (parsed by float(), correctly rounded) and of
// the binary log, as bits.
const char* const kCompare = R"(
import csv, struct, sys
import numpy as np
def bits(a): return np.ascontiguousarray(np.asarray(a, dtype='<f8')).view('<u8')
def from_csv(path):
    with open(path, newline='') as f:
        rows = list(csv.reader(f))
    return rows[0][1:], np.array([[float(x) for x in r] for r in rows[1:]])
)";

TEST(H5LogWriter, H5pyReadsTheCsvOfTheSameRunToTheBit) {
  TempDir dir;
  testing::write_log_run(dir, LogFormat::Csv);
  testing::write_log_run(dir, LogFormat::H5, {.compression = 0});
  int status = 0;
  const std::string out = testing::run_python(dir, std::string(kCompare) + R"(
import h5py
d = sys.argv[0].rsplit('/', 1)[0]
for scope in ['arm', 'plain']:
    labels, rows = from_csv(d + '/csv/' + scope + '.csv')
    with h5py.File(d + '/h5/' + scope + '.h5', 'r') as f:
        g = f[scope]
        got = [x.decode() if isinstance(x, bytes) else x for x in g['values'].attrs['labels']]
        assert got == labels, (got, labels)
        assert g['t'].shape == (rows.shape[0],), g['t'].shape
        assert np.array_equal(bits(g['t'][:]), bits(rows[:, 0])), scope + ' t'
        assert np.array_equal(bits(g['values'][:]), bits(rows[:, 1:])), scope + ' values'
    print(scope, rows.shape[0], 'rows equal')
print('OK')
)",
                                              status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("arm 2001 rows equal"), std::string::npos) << out;
  EXPECT_NE(out.find("OK"), std::string::npos) << out;
}

TEST(H5LogWriter, CompressedChunksReadBackAsWritten) {
  TempDir dir;
  const size_t width = 5, chunk = h5_chunk_rows(width), n = 2 * chunk + 17;
  const auto rows = testing::awkward_rows(n, width);
  const auto w = make_h5_log_writer(6);
  w->open(dir.file("x.h5"), "sub/x", {"a", "b", "c", "d", "é"});
  // uneven blocks, a flush in the middle of a chunk
  ASSERT_TRUE(w->append(rows.data(), 3));
  ASSERT_TRUE(w->flush());
  ASSERT_TRUE(w->append(rows.data() + 3 * (width + 1), chunk));
  ASSERT_TRUE(w->append(rows.data() + (3 + chunk) * (width + 1), n - 3 - chunk));
  ASSERT_TRUE(w->close());
  EXPECT_EQ(w->error(), "");
  std::string scope;
  const Table t = read_h5_log(dir.file("x.h5"), &scope);
  EXPECT_EQ(scope, "sub/x");
  ASSERT_EQ(t.rows, n);
  EXPECT_EQ(t.names, (std::vector<std::string>{"t", "a", "b", "c", "d", "é"}));
  for (size_t r = 0; r < n; ++r)
    for (size_t c = 0; c <= width; ++c)
      ASSERT_EQ(std::memcmp(&t.data[c * n + r], &rows[r * (width + 1) + c], sizeof(double)), 0)
          << "row " << r << " column " << c;
}

TEST(H5LogWriter, UnwritablePathThrowsNamingIt) {
  TempDir dir;
  dir.write("file", "x");
  const auto w = make_h5_log_writer();
  try {
    w->open(dir.file("file/x.h5"), "x", {"a"});
    FAIL() << "opened a file under a file";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("file/x.h5"), std::string::npos) << e.what();
  }
}

// Forks a child that writes `n` rows of `width` through `writer` to `path` and then waits to be killed;
// kills it with SIGKILL once it says it wrote them.
template <class Make>
void write_and_get_killed(Make make, const std::string& path, size_t n, size_t width) {
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(ready[0]);
    const auto rows = testing::awkward_rows(n, width);
    std::vector<std::string> labels;
    for (size_t c = 0; c < width; ++c) labels.push_back("c" + std::to_string(c));
    auto w = make();
    w->open(path, "killed", labels);
    w->append(rows.data(), n);
    const char ok = 'k';
    if (write(ready[1], &ok, 1) != 1) _exit(3);
    for (;;) pause();  // never closes: the parent kills it
  }
  close(ready[1]);
  char got = 0;
  ASSERT_EQ(read(ready[0], &got, 1), 1);
  close(ready[0]);
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
}

TEST(H5LogWriter, AKilledRunLeavesTheFlushedChunksReadable) {
  TempDir dir;
  const size_t width = 3, chunk = h5_chunk_rows(width), n = 2 * chunk + 100;
  const std::string path = dir.file("killed.h5.partial");
  write_and_get_killed([] { return make_h5_log_writer(); }, path, n, width);
  const Table t = read_log_table(path);  // .partial: still read as h5
  ASSERT_EQ(t.rows, 2 * chunk) << "the two flushed chunks, not the 100 rows after them";
  const auto rows = testing::awkward_rows(n, width);
  for (size_t r = 0; r < t.rows; ++r)
    for (size_t c = 0; c <= width; ++c)
      ASSERT_EQ(std::memcmp(&t.data[c * t.rows + r], &rows[r * (width + 1) + c], sizeof(double)), 0);
  int status = 0;
  const std::string out = testing::run_python(dir, R"(
import h5py
with h5py.File(')" + path + R"(', 'r') as f:
    print(f['killed/t'].shape[0], f['killed/values'].shape)
)",
                                              status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_EQ(out, std::to_string(2 * chunk) + " (" + std::to_string(2 * chunk) + ", 3)\n");
}

}  // namespace
}  // namespace blocksim
