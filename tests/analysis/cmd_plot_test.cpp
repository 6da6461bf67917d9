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

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// Four FILE:COLUMN arguments are four lines: the SVG holds four legend entries, each once (the Figure 5
// script once passed four files and four --columns and got sixteen).
TEST(CmdPlot, FileColumnPairsDrawOneLineEach) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const TempDir dir;
  const std::string pid = dir.write("pid/joints.csv", kCsv), smc = dir.write("smc/joints.csv", kCsv),
                    ismc = dir.write("ismc/joints.csv", kCsv);
  const std::string svg = dir.file("fig5.svg"), script = dir.file("fig5.gp");
  const ProcessResult r =
      run_blocksim({"plot", pid + ":q1", smc + ":q1", ismc + ":q1", ismc + ":q1_ref", "--labels",
                    "PIDline,SMCline,ISMCline,REFline", "-o", svg, "--script", script});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string g = read_file(script);
  EXPECT_EQ(count(g, " skip 1 using "), 4u) << g;
  EXPECT_EQ(count(g, " title '"), 4u) << g;
  const std::string data = read_file(svg);
  for (const char* label : {">PIDline<", ">SMCline<", ">ISMCline<", ">REFline<"})
    EXPECT_EQ(count(data, label), 1u) << label;
  // An unknown column of one file is that file's error.
  const ProcessResult bad = run_blocksim({"plot", pid + ":q1", smc + ":q9", "-o", svg});
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err.rfind(smc + ":1:1: error: no column 'q9' in the header", 0), 0u) << bad.err;
}

// A convergence log: iteration on x (--x), best and mean on a log axis, each controller one panel.
TEST(CmdPlot, AnyXColumnLogAxisAndPanels) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const TempDir dir;
  const std::string conv =
      dir.write("convergence.csv", "iteration,best,mean\n1,0.5,3\n2,0.1,1\n3,0.01,0.2\n");
  const std::string png = dir.file("conv.png"), script = dir.file("conv.gp");
  ProcessResult r = run_blocksim({"plot", conv, "--x", "iteration", "--logy", "-o", png, "--script", script});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string g = read_file(script);
  EXPECT_NE(g.find("set xlabel 'iteration'"), std::string::npos) << g;
  EXPECT_NE(g.find("set logscale y"), std::string::npos) << g;
  EXPECT_EQ(count(g, " skip 1 using 1:"), 2u) << g;
  // Without --x the first column must be t, as for any scope file.
  r = run_blocksim({"plot", conv, "-o", png});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("the first column is 'iteration', expected 't'"), std::string::npos) << r.err;
  // --panels: q1 (with its reference) and q2 in two panels, the transient beside each with --zoom.
  const std::string a = dir.write("a.csv", "t,q1,q1_ref,q2\n0,0,1,0\n1,1,1,0.5\n10,1,1,1\n"),
                    b = dir.write("b.csv", "t,q1,q1_ref,q2\n0,0,1,0\n1,0.9,1,0.4\n10,1,1,1\n");
  r = run_blocksim({"plot", a, b, "--columns", "q1,q1_ref,q2", "--panels", "--zoom", "0:2", "-o", png,
                    "--script", script});
  ASSERT_EQ(r.status, 0) << r.err;
  g = read_file(script);
  EXPECT_NE(g.find("set multiplot layout 2,2 "), std::string::npos) << g;
  EXPECT_EQ(count(g, "\nplot "), 4u) << g;
  EXPECT_EQ(count(g, " title '"), 3u) << g;  // a, b and one reference: the first panel's legend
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
