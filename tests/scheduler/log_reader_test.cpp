// read_log_table: one run's logs in the three formats read back as the same table, to the bit; the format
// follows the extension (a .partial one too); what is not a log is an InputError naming the file.
#include <gtest/gtest.h>

#include <cstring>

#include "logio/log_reader.hpp"
#include "tests/scheduler/log_format_helpers.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

using testing::TempDir;

void expect_same(const Table& a, const Table& b) {
  EXPECT_EQ(a.names, b.names);
  ASSERT_EQ(a.rows, b.rows);
  ASSERT_EQ(a.data.size(), b.data.size());
  EXPECT_EQ(std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(double)), 0) << b.file;
}

TEST(LogReader, ReadsOneRunAlikeInEveryFormat) {
  TempDir dir;
  testing::write_log_run(dir, LogFormat::Csv);
  testing::write_log_run(dir, LogFormat::H5, {.compression = 3});
  testing::write_log_run(dir, LogFormat::Mat);
  for (const char* scope : {"arm", "plain"}) {
    const Table csv = read_log_table(dir.file(std::string("csv/") + scope + ".csv"));
    ASSERT_EQ(csv.rows, 2001u);
    expect_same(csv, read_log_table(dir.file(std::string("h5/") + scope + ".h5")));
    expect_same(csv, read_log_table(dir.file(std::string("mat/") + scope + ".mat")));
  }
}

TEST(LogReader, TheExtensionChoosesTheFormat) {
  EXPECT_EQ(log_format_of("out/a.csv"), LogFormat::Csv);
  EXPECT_EQ(log_format_of("out/a.h5.partial"), LogFormat::H5);
  EXPECT_EQ(log_format_of("a.mat"), LogFormat::Mat);
  EXPECT_EQ(log_format_of("a.txt"), LogFormat::Csv);
}

TEST(LogReader, WhatIsNotALogIsAnInputErrorAtTheFile) {
  TempDir dir;
  const std::string fake = dir.write("fake.h5", "t,a\n0,1\n");
  const std::string fake_mat = dir.write("fake.mat", "not a MAT-file at all, but long enough to have a header ....."
                                                     "............................................................");
  for (const std::string& path : {fake, fake_mat, dir.file("missing.h5")}) {
    try {
      read_log_table(path);
      FAIL() << path << " read as a log";
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().file, path);
    }
  }
}

TEST(LogReader, RefusesWhatTheCsvReaderRefuses) {
  TempDir dir;
  const auto w = make_log_writer(LogFormat::H5, {});
  w->open(dir.file("back.h5"), "back", {"a"});
  const double rows[] = {1, 0, 0.5, std::nan(""), 0.2, 1};  // time goes back at row 3; a NaN at row 2
  ASSERT_TRUE(w->append(rows, 3));
  ASSERT_TRUE(w->close());
  EXPECT_THROW(read_log_table(dir.file("back.h5")), InputError);
  CsvOptions any = csv_options(FirstColumn::Any);
  EXPECT_EQ(read_log_table(dir.file("back.h5"), any).rows, 3u);
  any.finite = true;
  EXPECT_THROW(read_log_table(dir.file("back.h5"), any), InputError);
}

}  // namespace
}  // namespace blocksim
