// `blocksim plot` end to end: real PNG and SVG files when gnuplot is installed, and the errors when it is
// missing or fails.
#include <gtest/gtest.h>

#include "tests/support/run_blocksim.hpp"

namespace blocksim::testing {
namespace {

bool have_gnuplot() {
  return have_command("gnuplot");
}

const char* const kCsv = "t,q1[rad],q1_ref[rad]\n0,0,1\n0.5,0.7,1\n1,0.95,1\n1.5,1.01,1\n2,1,1\n";

TEST(CmdPlot, WritesAPng) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const TempDir dir;
  const std::string a = dir.write("pid/joints.csv", kCsv), b = dir.write("smc/joints.csv", kCsv);
  const std::string png = dir.file("pics/step.png");  // the folder does not exist yet
  const ProcessResult r =
      run_blocksim({"plot", a, b, "-o", png, "--columns", "q1,q1_ref", "--title", "Joint 1"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string data = read_file(png);
  ASSERT_GT(data.size(), 8u);
  EXPECT_EQ(data.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(CmdPlot, WritesAnSvg) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const TempDir dir;
  const std::string a = dir.write("joints.csv", kCsv);
  const std::string svg = dir.file("step.svg");
  const ProcessResult r = run_blocksim({"plot", a, "-o", svg});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string data = read_file(svg);
  EXPECT_NE(data.find("<svg"), std::string::npos);
  EXPECT_NE(data.find("q1_ref"), std::string::npos);  // the legend entry, not turned into a subscript
}

TEST(CmdPlot, MissingGnuplotIsAClearError) {
  const TempDir dir;
  const std::string a = dir.write("joints.csv", kCsv);
  const ProcessResult r =
      run_blocksim({"plot", a, "-o", dir.file("x.png")}, ProcessOptions().set_env("PATH", "/nonexistent"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: cannot run gnuplot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("apt-get install gnuplot-nox"), std::string::npos) << r.err;
}

TEST(CmdPlot, GnuplotFailureIsReported) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const TempDir dir;
  const std::string a = dir.write("joints.csv", kCsv);
  // The output's folder is a regular file: gnuplot cannot open the output.
  const ProcessResult r = run_blocksim({"plot", a, "-o", a + "/x.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: gnuplot failed with exit status"), std::string::npos) << r.err;
}

TEST(CmdPlot, InputErrors) {
  const TempDir dir;
  const std::string a = dir.write("joints.csv", kCsv);
  ProcessResult r = run_blocksim({"plot", a, "-o", dir.file("x.jpg")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("x.jpg: error: unsupported image type '.jpg'"), std::string::npos) << r.err;
  r = run_blocksim({"plot", a, "-o", "x.png", "--columns", "q7"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            a + ":1:1: error: no column 'q7' in the header\n" + a + ":1:1: note: did you mean 'q1'?\n");
  const std::string bad = dir.write("bad.csv", "x,y\n0,1\n");
  r = run_blocksim({"plot", bad, "-o", "x.png"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ":1:1: error: the first column is 'x', expected 't'"), std::string::npos);
  r = run_blocksim({"plot", a});  // no -o
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace blocksim::testing
