// Reading scope CSV files, and the FILE:LINE:COL of every kind of bad input.
#include "util/csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/support/error_text.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

// The formatted error for parsing `text` as file "f.csv", or "" if it parses.
std::string error_of(const std::string& text) {
  return testing::error_text([&] { parse_csv_table(text, "f.csv"); });
}

TEST(CsvTable, ParsesIntoColumns) {
  const Table t = parse_csv_table("t,q1[rad],tau1 (Nm)\n0,1,2\n0.5,3,4\n1,5,6\n", "f.csv");
  ASSERT_EQ(t.columns(), 3u);
  ASSERT_EQ(t.rows, 3u);
  EXPECT_EQ(t.names[1], "q1[rad]");
  EXPECT_EQ(t.names[2], "tau1 (Nm)");
  EXPECT_EQ(t.time()[1], 0.5);
  EXPECT_EQ(t.column(1)[2], 5);
  EXPECT_EQ(t.column(2)[0], 2);
  EXPECT_EQ(t.data.size(), 9u);
  EXPECT_EQ(t.data[3], 1);  // column-major: column 1 starts at index rows
  EXPECT_EQ(t.header_cols[2], 11);
}

// What the writers put in a cell reads back as the text itself: plain text as it is, text with a comma, a quote
// or a line break in quotes with the quote doubled.
TEST(CsvCell, QuotesOnlyWhatNeedsItAndReadsBack) {
  EXPECT_EQ(csv_cell("q1[rad]"), "q1[rad]");
  EXPECT_EQ(csv_cell("x,y"), "\"x,y\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("two\nlines"), "\"two\nlines\"");
  const std::vector<std::string> labels = {"t", "x,y", "say \"hi\"", "plain"};
  std::string header;
  for (const auto& l : labels) header += (header.empty() ? "" : ",") + csv_cell(l);
  const Table t = parse_csv_table(header + "\n0,1,2,3\n", "f.csv");
  EXPECT_EQ(t.names, labels);
}

TEST(CsvTable, FindsColumnsByHeaderOrBareName) {
  const Table t = parse_csv_table("t,q1[rad],q1_ref[rad],e\n0,1,2,3\n", "f.csv");
  EXPECT_EQ(t.find("q1[rad]"), 1u);
  EXPECT_EQ(t.find("q1"), 1u);
  EXPECT_EQ(t.find("q1_ref"), 2u);
  EXPECT_EQ(t.find("e"), 3u);
  EXPECT_FALSE(t.find("q2").has_value());
}

TEST(CsvTable, AcceptsCrLfBlankLinesQuotesSignsAndNan) {
  const Table t = parse_csv_table("t,\"a,b\",c\r\n\r\n0,+1,nan\r\n1, 2 ,-inf\r\n\n", "f.csv");
  EXPECT_EQ(t.names[1], "a,b");
  EXPECT_EQ(t.rows, 2u);
  EXPECT_EQ(t.column(1)[0], 1);
  EXPECT_EQ(t.column(1)[1], 2);
  EXPECT_TRUE(std::isnan(t.column(2)[0]));
  EXPECT_TRUE(std::isinf(t.column(2)[1]));
}

TEST(CsvTable, HeaderOnlyHasNoRows) {
  EXPECT_EQ(parse_csv_table("t,a\n", "f.csv").rows, 0u);
}

TEST(CsvTable, NonNumberCellIsReportedAtItsColumn) {
  EXPECT_EQ(error_of("t,a,b\n0,1,2\n1,2,x3\n"), "f.csv:3:5: error: 'x3' is not a number");
  EXPECT_EQ(error_of("t,a\n0,1.5.2\n"), "f.csv:2:3: error: '1.5.2' is not a number");
  EXPECT_EQ(error_of("t,a\n0,\n"), "f.csv:2:3: error: empty cell, expected a number");
}

TEST(CsvTable, RaggedRowsAreReported) {
  EXPECT_EQ(error_of("t,a,b\n0,1,2\n1,2\n"), "f.csv:3:4: error: row has 2 cells, the header has 3 columns");
  EXPECT_EQ(error_of("t,a\n0,1,2\n"), "f.csv:2:5: error: row has 3 cells, the header has 2 columns");
}

TEST(CsvTable, MissingTimeColumnIsReported) {
  const std::string e = error_of("time,a\n0,1\n");
  EXPECT_EQ(e.substr(0, e.find('\n')), "f.csv:1:1: error: the first column is 'time', expected 't'");
  EXPECT_NE(e.find("note: scope files start with the header"), std::string::npos);
  EXPECT_EQ(error_of("t[s],a\n0,1\n"), "");  // a unit on t is fine
}

TEST(CsvTable, OtherHeaderProblems) {
  EXPECT_EQ(error_of("").substr(0, 40), "f.csv:1:1: error: empty file, expected a");
  EXPECT_EQ(error_of("t,a,,b\n"), "f.csv:1:5: error: empty column name in the header");
  EXPECT_EQ(error_of("t,a,a\n"), "f.csv:1:5: error: duplicate column 'a' (also column 2)");
  EXPECT_EQ(error_of("t,\"a\n"), "f.csv:1:3: error: unterminated quoted cell");
}

TEST(CsvTable, TimeMustNotGoBackwards) {
  EXPECT_EQ(error_of("t,a\n0,1\n0.5,1\n0.25,1\n"),
            "f.csv:4:1: error: time goes backwards: t=0.25 after t=0.5 (sort the rows by time)");
  EXPECT_EQ(error_of("t,a\n0,1\nnan,1\n"), "f.csv:3:1: error: time is not a finite number");
  EXPECT_EQ(error_of("t,a\n0,1\n0,2\n"), "");  // repeated times are allowed
}

// from_file's reading: time in any named column, no NaN or Inf anywhere.
TEST(CsvTable, TimeColumnByNameAndFiniteCells) {
  CsvOptions o;
  o.time_column = "time", o.time_first = false, o.finite = true;
  const Table t = parse_csv_table("v,time[s]\n1,0\n2,0.5\n", "f.csv", o);
  EXPECT_EQ(t.time_index, 1u);
  EXPECT_EQ(t.time()[1], 0.5);
  const auto error = [&](const std::string& text) {
    return testing::error_text([&] { parse_csv_table(text, "f.csv", o); });
  };
  EXPECT_EQ(error("v,time\n1,1\n2,0\n"),
            "f.csv:3:3: error: time goes backwards: t=0 after t=1 (sort the rows by time)");
  EXPECT_EQ(error("v,time\nnan,1\n").substr(0, 48), "f.csv:2:1: error: 'nan' is not a finite number: ");
  EXPECT_EQ(error("v,tme\n1,0\n"),
            "f.csv:1:1: error: no time column 'time' in the header\n"
            "f.csv:1:1: note: did you mean 'tme'?\n"
            "f.csv:1:1: note: the columns are: v, tme");
  EXPECT_EQ(error("0,1\n1,2\n").substr(0, 80),
            "f.csv:1:1: error: the first line holds numbers, expected a header line naming th");
  EXPECT_EQ(testing::error_text([] { parse_csv_table("t,a\n0,nan\n", "f.csv"); }), "");  // scopes log NaN
}

TEST(CsvTable, MissingFileIsReported) {
  EXPECT_EQ(testing::error_text([] { read_csv_table("/nonexistent/x.csv"); }),
            "/nonexistent/x.csv: error: cannot open file");
}

}  // namespace
}  // namespace blocksim
