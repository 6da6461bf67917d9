// A whole `blocksim run` writing an h5 or MAT v7.3 log, killed with SIGKILL once some chunks are in the file:
// it leaves FILE.partial and never the final name. Our reader and h5py read FILE.partial as the run was at
// its last flush: rows of the run from its start, each right (y = t, the closed form of y' = 1, y(0) = 0).
// A kill that lands inside HDF5's flush itself may leave a file no reader takes (an InputError, never
// wrong rows); the test then kills another run, and asks for one readable file out of three tries.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

#include "scheduler/h5_growing.hpp"
#include "logio/log_reader.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/run_python.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

constexpr double kDt = 1.0e-6;

// y' = 1 at dt 1e-6 for far longer than any test waits: the run is always killed.
const char* const kLongRun = R"(name: long
solver: {method: rk4, t_end: 90.0, dt: 1.0e-6}
blocks:
  - {name: one, type: constant, params: {value: 1.0}}
  - {name: y, type: integrator, params: {x0: 0}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y]}}
connections: [one -> y, y -> scope]
)";

size_t file_size(const std::string& path) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(path, ec);
  return ec ? 0 : static_cast<size_t>(n);
}

// Runs kLongRun with --log-format `format` into DIR/`name`, and kills it once its log holds `bytes` bytes.
void run_and_kill(const TempDir& dir, const std::string& name, const std::string& format, size_t bytes) {
  testing::Process child = testing::spawn_blocksim(
      {"run", dir.file("long.yaml"), "--out", dir.file(name), "--log-format", format, "-q"},
      testing::ProcessOptions().timeout(300));
  const std::string partial = dir.file(name + "/y." + format + ".partial");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (file_size(partial) < bytes && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(::kill(child.pid(), SIGKILL), 0);
  const testing::ProcessResult r = child.wait();
  ASSERT_EQ(r.signal, SIGKILL) << "the run ended before it was killed: " << r.err;
}

// The log a killed run left, when a reader takes it: rows of the run from its start, each one right.
void expect_rows_from_the_start(const Table& t) {
  ASSERT_EQ(t.names, (std::vector<std::string>{"t", "y"}));
  for (size_t r = 0; r < t.rows; ++r) {
    const double time = t.data[r], y = t.data[t.rows + r];
    ASSERT_NEAR(time, static_cast<double>(r) * kDt, 1e-9) << "row " << r;
    ASSERT_NEAR(y, time, 1e-9) << "row " << r;
  }
}

void check_killed_run(const std::string& format) {
  TempDir dir;
  dir.write("long.yaml", kLongRun);
  const size_t chunk = h5_chunk_rows(1);  // rows per chunk; a chunk of t and one of y: 16 bytes a row
  bool read_one = false;
  for (int attempt = 0; attempt < 3 && !read_one; ++attempt) {
    const std::string name = "out" + std::to_string(attempt);
    run_and_kill(dir, name, format, 3 * chunk * 16);
    const std::string partial = dir.file(name + "/y." + format + ".partial");
    EXPECT_FALSE(std::filesystem::exists(dir.file(name + "/y." + format)))
        << "a killed run left a log under its final name";
    ASSERT_TRUE(std::filesystem::exists(partial));
    try {
      const Table t = read_log_table(partial);
      EXPECT_GE(t.rows, chunk) << "the chunks in the file were not flushed";
      expect_rows_from_the_start(t);
      read_one = true;
      // h5py reads the same rows: t and y as the h5 log keeps them, or MATLAB's 1 x N rows of v7.3
      const std::string t_y = format == "h5" ? "f['scope/t'][:], f['scope/values'][:, 0]"
                                             : "f['scope/time'][0, :], f['scope/signals/values'][0, :]";
      int status = 0;
      const std::string out = testing::run_python(dir, "import h5py, numpy as np\nwith h5py.File('" + partial +
                                                           "', 'r') as f:\n    t, y = " + t_y + R"(
assert t.shape == y.shape == ()" + std::to_string(t.rows) + R"(,), (t.shape, y.shape)
assert np.allclose(t, np.arange(t.shape[0]) * 1e-6, rtol=0, atol=1e-9)
assert np.allclose(y, t, rtol=0, atol=1e-9)
print('OK')
)",
                                                  status);
      EXPECT_EQ(status, 0) << out;
    } catch (const InputError& e) {
      // killed inside HDF5's flush: a file no reader takes for a log, which is allowed; try again
      std::cerr << "attempt " << attempt << ": " << e.what() << "\n";
    }
  }
  EXPECT_TRUE(read_one) << "three killed runs, and no log readable up to its last flush";
}

TEST(KilledLogRun, AKilledH5RunLeavesItsPartialFileReadableUpToTheLastFlush) { check_killed_run("h5"); }

TEST(KilledLogRun, AKilledMat73RunLeavesItsPartialFileLoadableUpToTheLastFlush) { check_killed_run("mat"); }

}  // namespace
}  // namespace blocksim
