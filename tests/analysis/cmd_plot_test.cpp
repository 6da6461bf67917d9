// `blocksim plot` end to end: real PNG and SVG files when gnuplot is installed, and the errors when it is
// missing or fails.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/analysis/cli_helpers.hpp"

namespace blocksim::testing {
namespace {

bool have_gnuplot() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

const char* const kCsv = "t,q1[rad],q1_ref[rad]\n0,0,1\n0.5,0.7,1\n1,0.95,1\n1.5,1.01,1\n2,1,1\n";

TEST(CmdPlot, WritesAPng) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const ScratchDir dir("plot");
  const std::string a = dir.file("pid/joints.csv", kCsv), b = dir.file("smc/joints.csv", kCsv);
  const auto png = dir.path() / "pics" / "step.png";  // the folder does not exist yet
  const CommandResult r = run_blocksim("plot '" + a + "' '" + b + "' -o '" + png.string() +
                                       "' --columns q1,q1_ref --title 'Joint 1'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string data = read_file(png);
  ASSERT_GT(data.size(), 8u);
  EXPECT_EQ(data.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(CmdPlot, WritesAnSvg) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const ScratchDir dir("plot");
  const std::string a = dir.file("joints.csv", kCsv);
  const auto svg = dir.path() / "step.svg";
  const CommandResult r = run_blocksim("plot '" + a + "' -o '" + svg.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string data = read_file(svg);
  EXPECT_NE(data.find("<svg"), std::string::npos);
  EXPECT_NE(data.find("q1_ref"), std::string::npos);  // the legend entry, not turned into a subscript
}

TEST(CmdPlot, MissingGnuplotIsAClearError) {
  const ScratchDir dir("plot");
  const std::string a = dir.file("joints.csv", kCsv);
  const CommandResult r =
      run_blocksim("plot '" + a + "' -o '" + (dir.path() / "x.png").string() + "'", "PATH=/nonexistent");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: cannot run gnuplot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("apt-get install gnuplot-nox"), std::string::npos) << r.err;
}

TEST(CmdPlot, GnuplotFailureIsReported) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const ScratchDir dir("plot");
  const std::string a = dir.file("joints.csv", kCsv);
  // The output's folder is a regular file: gnuplot cannot open the output.
  const CommandResult r = run_blocksim("plot '" + a + "' -o '" + a + "/x.png'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: gnuplot failed with exit status"), std::string::npos) << r.err;
}

TEST(CmdPlot, InputErrors) {
  const ScratchDir dir("plot");
  const std::string a = dir.file("joints.csv", kCsv);
  CommandResult r = run_blocksim("plot '" + a + "' -o '" + (dir.path() / "x.jpg").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("x.jpg: error: unsupported image type '.jpg'"), std::string::npos) << r.err;
  r = run_blocksim("plot '" + a + "' -o x.png --columns q7");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            a + ":1:1: error: no column 'q7' in the header\n" + a + ":1:1: note: did you mean 'q1'?\n");
  const std::string bad = dir.file("bad.csv", "x,y\n0,1\n");
  r = run_blocksim("plot '" + bad + "' -o x.png");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ":1:1: error: the first column is 'x', expected 't'"), std::string::npos);
  r = run_blocksim("plot '" + a + "'");  // no -o
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace blocksim::testing
