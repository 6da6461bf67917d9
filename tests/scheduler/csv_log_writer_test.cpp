// The CSV LogWriter (scheduler/csv_log_writer.hpp): the header and rows in the text of README "Scopes",
// written out in whole lines only, and an error that names the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "scheduler/csv_log_writer.hpp"
#include "tests/support/run_helpers.hpp"

namespace blocksim {
namespace {

using testing::read_file;
using testing::TempDir;

TEST(CsvLogWriter, WritesTheHeaderAndOneLinePerRow) {
  TempDir dir;
  CsvLogWriter w;
  w.open(dir.file("sub/s.csv"), "s", {"x", "y,z"});  // the folder is created
  const std::vector<double> rows = {0, 1.5, 0.1, 0.25, -2, 100};
  ASSERT_TRUE(w.append(rows.data(), 2));
  ASSERT_TRUE(w.close());
  EXPECT_EQ(read_file(dir.file("sub/s.csv")), "t,x,\"y,z\"\n0,1.5,0.1\n0.25,-2,100\n");
  EXPECT_EQ(w.error(), "");
}

TEST(CsvLogWriter, FlushMakesTheRowsSoFarReadableAndWriteOutsEndAtALine) {
  TempDir dir;
  const std::string path = dir.file("s.csv");
  CsvLogWriter w;
  w.open(path, "s", {"a", "b"});
  std::vector<double> row = {0, 1.0 / 3, 2.0 / 3};
  size_t rows = 0;
  while (read_file(path).size() < 3 * CsvLogWriter::kBuffer) {  // several write-outs, none forced
    row[0] = static_cast<double>(rows++) * 1e-3;
    ASSERT_TRUE(w.append(row.data(), 1));
    const std::string text = read_file(path);
    if (!text.empty()) {
      ASSERT_EQ(text.back(), '\n') << "a write-out ended inside a line";
    }
  }
  ASSERT_TRUE(w.append(row.data(), 1));
  ++rows;
  ASSERT_TRUE(w.flush());
  EXPECT_EQ(testing::csv_rows(read_file(path), "t,a,b"), rows);
  ASSERT_TRUE(w.close());
  EXPECT_EQ(testing::csv_rows(read_file(path), "t,a,b"), rows);
}

TEST(CsvLogWriter, AFullDeviceIsAnErrorNamingTheFile) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  CsvLogWriter w;
  w.open("/dev/full", "s", {"a"});
  const std::vector<double> row = {0, 1};
  EXPECT_TRUE(w.append(row.data(), 1));  // buffered
  EXPECT_FALSE(w.flush());
  EXPECT_EQ(w.error(), "cannot write '/dev/full': No space left on device");
  EXPECT_FALSE(w.append(row.data(), 1)) << "no row is taken after an error";
  EXPECT_FALSE(w.close());
  EXPECT_EQ(w.error(), "cannot write '/dev/full': No space left on device");
}

TEST(CsvLogWriter, AFileThatCannotBeCreatedThrows) {
  TempDir dir;
  dir.write("plain", "x");
  CsvLogWriter w;
  EXPECT_THROW(w.open(dir.file("plain/s.csv"), "s", {"a"}), std::exception);  // `plain` is a file
}

}  // namespace
}  // namespace blocksim
