// The mat scope log: h5py (v7.3) and scipy.io.loadmat (v5) find the CSV of the same run in the structure with
// time to the bit, labels included; matio (through read_mat_log) reads both versions; a killed v7.3 run leaves
// its flushed chunks loadable, a killed v5 run an empty file that no reader takes for a MAT-file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "scheduler/h5_growing.hpp"
#include "logio/log_reader.hpp"
#include "scheduler/mat_log_writer.hpp"
#include "tests/scheduler/log_format_helpers.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

const char* const kCompare = R"(
import csv, sys
import numpy as np
def bits(a): return np.ascontiguousarray(np.asarray(a, dtype='<f8')).view('<u8')
def from_csv(path):
    with open(path, newline='') as f:
        rows = list(csv.reader(f))
    return rows[0][1:], np.array([[float(x) for x in r] for r in rows[1:]])
d = sys.argv[0].rsplit('/', 1)[0]
)";

TEST(MatLogWriter, H5pyReadsV73AsTheCsvOfTheSameRunToTheBit) {
  TempDir dir;
  testing::write_log_run(dir, LogFormat::Csv);
  testing::write_log_run(dir, LogFormat::Mat);
  int status = 0;
  const std::string out = testing::run_python(dir, std::string(kCompare) + R"(
import h5py
def text(f, ds): return ''.join(chr(c) for c in ds[:].flatten())
for scope in ['arm', 'plain']:
    labels, rows = from_csv(d + '/csv/' + scope + '.csv')
    with h5py.File(d + '/mat/' + scope + '.mat', 'r') as f:
        with open(d + '/mat/' + scope + '.mat', 'rb') as raw:
            assert raw.read(10) == b'MATLAB 7.3', 'the MAT-file header'
        v = f[scope]
        assert v.attrs['MATLAB_class'] == b'struct'
        assert v['time'].shape == (1, rows.shape[0]), v['time'].shape   # MATLAB's N x 1, reversed
        assert np.array_equal(bits(v['time'][0, :]), bits(rows[:, 0])), scope + ' time'
        assert np.array_equal(bits(v['signals/values'][:].T), bits(rows[:, 1:])), scope + ' values'
        got = [text(f, f[ref]) for ref in v['signals/label'][:, 0]]
        assert got == labels, (got, labels)
        assert text(f, v['blockName']) == scope
        assert v['signals/dimensions'][0, 0] == len(labels)
    print(scope, rows.shape[0], 'rows equal')
print('OK')
)",
                                              status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("arm 2001 rows equal"), std::string::npos) << out;
  EXPECT_NE(out.find("OK"), std::string::npos) << out;
}

TEST(MatLogWriter, ScipyLoadsV5AsTheCsvOfTheSameRunToTheBit) {
  TempDir dir;
  testing::write_log_run(dir, LogFormat::Csv);
  testing::write_log_run(dir, LogFormat::Mat, {.mat_version = MatVersion::V5});
  int status = 0;
  const std::string out = testing::run_python(dir, std::string(kCompare) + R"(
import scipy.io
for scope in ['arm', 'plain']:
    labels, rows = from_csv(d + '/csv/' + scope + '.csv')
    m = scipy.io.loadmat(d + '/mat/' + scope + '.mat', simplify_cells=True)
    v = m[scope]
    assert np.array_equal(bits(np.atleast_1d(v['time'])), bits(rows[:, 0])), scope + ' time'
    values = v['signals']['values'].reshape(rows.shape[0], -1)
    assert np.array_equal(bits(values), bits(rows[:, 1:])), scope + ' values'
    got = [str(x) for x in np.atleast_1d(v['signals']['label'])]
    assert got == labels, (got, labels)
    assert v['blockName'] == scope
    print(scope, rows.shape[0], 'rows equal')
print('OK')
)",
                                              status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("arm 2001 rows equal"), std::string::npos) << out;
  EXPECT_NE(out.find("OK"), std::string::npos) << out;
}

void expect_same_bits(const Table& t, const std::vector<double>& rows, size_t width) {
  for (size_t r = 0; r < t.rows; ++r)
    for (size_t c = 0; c <= width; ++c)
      ASSERT_EQ(std::memcmp(&t.data[c * t.rows + r], &rows[r * (width + 1) + c], sizeof(double)), 0)
          << "row " << r << " column " << c;
}

TEST(MatLogWriter, MatioReadsBothVersionsAsWritten) {
  TempDir dir;
  const size_t width = 4, chunk = h5_chunk_rows(width), n = chunk + 33;
  const auto rows = testing::awkward_rows(n, width);
  const std::vector<std::string> labels = {"a", "b,c", "", "plant/q"};
  for (MatVersion v : {MatVersion::V73, MatVersion::V5}) {
    for (int compression : {0, 4}) {
      const std::string path = dir.file("x" + std::to_string(static_cast<int>(v)) + std::to_string(compression) + ".mat");
      const auto w = make_mat_log_writer(v, compression);
      w->open(path, "plant/arm", labels);
      ASSERT_TRUE(w->append(rows.data(), 10));
      ASSERT_TRUE(w->flush());
      ASSERT_TRUE(w->append(rows.data() + 10 * (width + 1), n - 10));
      ASSERT_TRUE(w->close()) << w->error();
      std::string scope;
      const Table t = read_mat_log(path, &scope);
      EXPECT_EQ(scope, "plant/arm");
      ASSERT_EQ(t.rows, n);
      EXPECT_EQ(t.names, (std::vector<std::string>{"t", "a", "b,c", "", "plant/q"}));
      expect_same_bits(t, rows, width);
    }
  }
}

// MATLAB's text is UTF-16: a label outside ASCII is its UTF-16 code units (a surrogate pair beyond the BMP),
// read back as itself by h5py (v7.3), our reader (both) and scipy (v5, characters of the BMP).
TEST(MatLogWriter, NonAsciiLabelsAreUtf16AsMatlabKeepsText) {
  TempDir dir;
  const std::vector<std::string> labels = {"\xCE\xB8\xE2\x82\x81 (rad)", "\xF0\x9F\x98\x80 x", "plain"};
  const auto rows = testing::awkward_rows(10, labels.size());
  for (MatVersion v : {MatVersion::V73, MatVersion::V5}) {
    const std::string path = dir.file(v == MatVersion::V73 ? "v73.mat" : "v5.mat");
    const auto w = make_mat_log_writer(v);
    w->open(path, "\xCE\xB8_arm", labels);
    ASSERT_TRUE(w->append(rows.data(), 10));
    ASSERT_TRUE(w->close()) << w->error();
    std::string scope;
    const Table t = read_mat_log(path, &scope);
    EXPECT_EQ(t.names, (std::vector<std::string>{"t", labels[0], labels[1], labels[2]}));
    EXPECT_EQ(scope, "\xCE\xB8_arm");
  }
  // for scipy, which cannot read a surrogate pair in a v5 file (below)
  const auto w = make_mat_log_writer(MatVersion::V5);
  w->open(dir.file("v5bmp.mat"), "\xCE\xB8_arm", {labels[0], labels[2]});
  ASSERT_TRUE(w->append(rows.data(), 1));
  ASSERT_TRUE(w->close()) << w->error();
  int status = 0;
  const std::string out = testing::run_python(dir, "d = '" + dir.file("") + R"('
import h5py, numpy as np, scipy.io
want = ['\u03b8\u2081 (rad)', '\U0001F600 x', 'plain']
def units(ds): return np.asarray(ds[:], dtype='<u2').flatten().tobytes()
with h5py.File(d + 'v73.mat', 'r') as f:
    v = f['x___arm']
    raw = [units(f[ref]) for ref in v['signals/label'][:, 0]]
    assert raw[0] == 'θ₁ (rad)'.encode('utf-16-le'), raw[0]
    assert len(raw[1]) == 2 * 4, 'the emoji is a surrogate pair, then " x"'
    assert [r.decode('utf-16-le') for r in raw] == want, raw
    assert units(v['blockName']).decode('utf-16-le') == '\u03b8_arm'
# scipy reads a char array's UTF-16 units through `uint16_codec` (by default the system's codec, which keeps
# ASCII only), and wants one character per unit, so no surrogate pair
m = scipy.io.loadmat(d + 'v5bmp.mat', simplify_cells=True, uint16_codec='utf-16-le')['x___arm']
got = [str(x) for x in m['signals']['label']]
assert got == [want[0], want[2]], got
assert m['blockName'] == '\u03b8_arm', m['blockName']
print('OK')
)",
                                                status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("OK"), std::string::npos) << out;
}

// This process's resident memory in kB: its peak since the last reset (VmHWM) or now (VmRSS).
long status_kb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

// 3 million rows of t and two values (72 MB of doubles) through the v5 writer: its peak memory stays that of
// its buffers (kMat5BufferRows rows), not of the rows, and the file still holds every row.
TEST(MatLogWriter, V5KeepsBoundedMemoryWhateverTheRows) {
  TempDir dir;
  const std::string path = dir.file("big.mat");
  const size_t width = 2, n = 3000000, block = 1000;
  std::vector<double> rows(block * (width + 1));
  const auto w = make_mat_log_writer(MatVersion::V5);
  w->open(path, "big", {"a", "b"});
  {
    std::ofstream reset("/proc/self/clear_refs");
    reset << "5";  // resets VmHWM to the resident size now
  }
  const long before = status_kb("VmRSS");
  ASSERT_GT(before, 0);
  for (size_t done = 0; done < n; done += block) {
    for (size_t r = 0; r < block; ++r) {
      const double t = static_cast<double>(done + r);
      rows[r * 3] = t, rows[r * 3 + 1] = 2 * t, rows[r * 3 + 2] = -t;
    }
    ASSERT_TRUE(w->append(rows.data(), block));
  }
  ASSERT_TRUE(w->close()) << w->error();
  const long peak = status_kb("VmHWM");
  EXPECT_LT(peak - before, 16 * 1024) << "kB more at the peak than before the rows: the writer holds them";
  EXPECT_GT(std::filesystem::file_size(path), n * 3 * sizeof(double));
  const Table t = read_mat_log(path);
  ASSERT_EQ(t.rows, n);
  for (size_t r : {size_t{0}, size_t{1}, n / 2, n - 1}) {
    EXPECT_EQ(t.data[r], static_cast<double>(r));
    EXPECT_EQ(t.data[n + r], 2.0 * static_cast<double>(r));
    EXPECT_EQ(t.data[2 * n + r], -static_cast<double>(r));
  }
}

TEST(MatLogWriter, VariableNamesAreMatlabIdentifiers) {
  EXPECT_EQ(mat_variable_name("arm"), "arm");
  EXPECT_EQ(mat_variable_name("plant/scope"), "plant_scope");
  EXPECT_EQ(mat_variable_name("2nd-try"), "x2nd_try");
  EXPECT_EQ(mat_variable_name(std::string(80, 'a')).size(), 63u);
}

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
    for (;;) pause();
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

TEST(MatLogWriter, AKilledV73RunLeavesTheFlushedChunksLoadable) {
  TempDir dir;
  const size_t width = 2, chunk = h5_chunk_rows(width), n = 3 * chunk + 5;
  const std::string path = dir.file("killed.mat.partial");
  write_and_get_killed([] { return make_mat_log_writer(MatVersion::V73); }, path, n, width);
  const Table t = read_log_table(path);
  ASSERT_EQ(t.rows, 3 * chunk);
  expect_same_bits(t, testing::awkward_rows(n, width), width);
}

TEST(MatLogWriter, AKilledV5RunLeavesAnEmptyFileNoReaderTakes) {
  TempDir dir;
  const std::string path = dir.file("killed.mat.partial");
  write_and_get_killed([] { return make_mat_log_writer(MatVersion::V5); }, path, 5000, 2);
  EXPECT_EQ(std::filesystem::file_size(path), 0u);
  EXPECT_THROW(read_log_table(path), InputError);
  int status = 0;
  const std::string out =
      testing::run_python(dir, "import scipy.io\nscipy.io.loadmat('" + path + "')\n", status);
  EXPECT_NE(status, 0) << "scipy loaded an empty file: " << out;
}

}  // namespace
}  // namespace blocksim
