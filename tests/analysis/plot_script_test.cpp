// Lines, legend names, axis labels and the gnuplot script text of `blocksim plot`.
#include "analysis/plot_script.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "util/input_error.hpp"

namespace blocksim::metrics {
namespace {

Table table(const std::string& file, const std::string& header) {
  std::string row = "0";  // one row of zeros, as wide as the header
  for (long i = 0; i < std::count(header.begin(), header.end(), ','); ++i) row += ",0";
  return parse_csv_table(header + "\n" + row + "\n", file);
}

Table joints(const std::string& file) {
  return parse_csv_table("t,q1[rad],q1_ref[rad],tau1[Nm]\n0,0,1,2\n1,1,1,2\n", file);
}

TEST(PlotSpec, OneFileNamesColumnsAndPutsTheCommonUnitOnTheAxis) {
  PlotOptions o;
  o.output = "out.png";
  o.columns = {"q1", "q1_ref"};
  const PlotSpec s = make_plot_spec({joints("a/joints.csv")}, o);
  ASSERT_EQ(s.lines.size(), 2u);
  EXPECT_EQ(s.lines[0].title, "q1");
  EXPECT_EQ(s.lines[0].column, 1u);
  EXPECT_FALSE(s.lines[0].dashed);
  EXPECT_EQ(s.lines[1].title, "q1_ref");
  EXPECT_TRUE(s.lines[1].dashed);
  EXPECT_EQ(s.ylabel, "q1, q1_ref [rad]");
  EXPECT_EQ(s.xlabel, "t [s]");
  EXPECT_EQ(s.format, ImageFormat::Png);
}

TEST(PlotSpec, MixedUnitsGoIntoTheLegend) {
  PlotOptions o;
  o.output = "out.svg";
  const PlotSpec s = make_plot_spec({joints("joints.csv")}, o);
  ASSERT_EQ(s.lines.size(), 3u);
  EXPECT_EQ(s.lines[0].title, "q1 [rad]");
  EXPECT_EQ(s.lines[2].title, "tau1 [Nm]");
  EXPECT_EQ(s.ylabel, "q1, q1_ref, tau1");
  EXPECT_EQ(s.format, ImageFormat::Svg);
}

TEST(PlotSpec, SeveralFilesAreToldApartByTheirFolders) {
  PlotOptions o;
  o.output = "cmp.png";
  o.columns = {"q1"};
  const PlotSpec s = make_plot_spec(
      {joints("out/pid/joints.csv"), joints("out/smc/joints.csv"), joints("out/ismc/other.csv")}, o);
  ASSERT_EQ(s.lines.size(), 3u);
  EXPECT_EQ(s.lines[0].title, "pid/joints: q1");
  EXPECT_EQ(s.lines[1].title, "smc/joints: q1");
  EXPECT_EQ(s.lines[2].title, "ismc/other: q1");
  EXPECT_EQ(s.lines[1].file, "out/smc/joints.csv");
  const PlotSpec stems = make_plot_spec({joints("pid.csv"), joints("smc.csv")}, o);
  EXPECT_EQ(stems.lines[0].title, "pid: q1");
}

TEST(PlotSpec, LabelsPerFileOrPerLine) {
  PlotOptions o;
  o.output = "cmp.png";
  o.columns = {"q1", "q1_ref"};
  o.labels = {"PID", "SMC"};
  const PlotSpec per_file = make_plot_spec({joints("a.csv"), joints("b.csv")}, o);
  EXPECT_EQ(per_file.lines[0].title, "PID: q1");
  EXPECT_EQ(per_file.lines[3].title, "SMC: q1_ref");
  o.labels = {"a", "b", "c", "d"};
  const PlotSpec per_line = make_plot_spec({joints("a.csv"), joints("b.csv")}, o);
  EXPECT_EQ(per_line.lines[2].title, "c");
  o.columns = {"q1"};
  o.labels = {"PID", "SMC"};
  EXPECT_EQ(make_plot_spec({joints("a.csv"), joints("b.csv")}, o).lines[1].title, "SMC");
  o.labels = {"x", "y", "z"};
  EXPECT_THROW(make_plot_spec({joints("a.csv"), joints("b.csv")}, o), InputError);
}

TEST(PlotSpec, ExplicitLabelsWin) {
  PlotOptions o;
  o.output = "x.PNG";
  o.xlabel = "time";
  o.ylabel = "angle";
  o.title = "T";
  const PlotSpec s = make_plot_spec({joints("j.csv")}, o);
  EXPECT_EQ(s.xlabel, "time");
  EXPECT_EQ(s.ylabel, "angle");
  EXPECT_EQ(s.title, "T");
  EXPECT_EQ(s.format, ImageFormat::Png);
}

TEST(PlotSpec, TimeUnitFromTheHeader) {
  PlotOptions o;
  o.output = "x.png";
  EXPECT_EQ(make_plot_spec({table("m.csv", "t[ms],a")}, o).xlabel, "t [ms]");
  EXPECT_EQ(make_plot_spec({table("m.csv", "t,a")}, o).ylabel, "a");
}

TEST(PlotSpec, Errors) {
  PlotOptions o;
  o.output = "x.jpg";
  try {
    make_plot_spec({joints("j.csv")}, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(),
              "x.jpg: error: unsupported image type '.jpg': the output must end in .png or .svg");
  }
  o.output = "x.png";
  o.columns = {"q2"};
  try {
    make_plot_spec({joints("j.csv")}, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(),
              "j.csv:1:1: error: no column 'q2' in the header\nj.csv:1:1: note: did you mean 'q1'?");
  }
  o.columns = {};
  EXPECT_THROW(make_plot_spec({table("e.csv", "t")}, o), InputError);
}

TEST(GnuplotScript, QuotesStrings) {
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quote("a\nb"), "'a b'");
}

TEST(GnuplotScript, PngScript) {
  PlotSpec s;
  s.output = "o'ut.png";
  s.title = "Step";
  s.xlabel = "t [s]";
  s.ylabel = "q1 [rad]";
  s.lines = {{"a.csv", 1, "q1", false}, {"a.csv", 2, "q1_ref", true}, {"b.csv", 1, "b: q1", false}};
  EXPECT_EQ(gnuplot_script(s),
            "# written by blocksim plot\n"
            "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
            "  set terminal pngcairo size 900,540 noenhanced font 'sans,11' linewidth 1.5\n"
            "} else {\n"
            "  set terminal png size 900,540 noenhanced\n"
            "}\n"
            "set output 'o''ut.png'\n"
            "set datafile separator ','\n"
            "set title 'Step'\n"
            "set xlabel 't [s]'\n"
            "set ylabel 'q1 [rad]'\n"
            "set grid\n"
            "set key outside top center horizontal box width 1\n"
            "set autoscale xfixmin\n"
            "set autoscale xfixmax\n"
            "plot 'a.csv' skip 1 using 1:2 with lines linetype 1 title 'q1', \\\n"
            "     'a.csv' skip 1 using 1:3 with lines linecolor rgb 'black' dashtype 2 title 'q1_ref', \\\n"
            "     'b.csv' skip 1 using 1:2 with lines linetype 2 title 'b: q1'\n"
            "unset output\n");
}

TEST(GnuplotScript, SvgScriptWithoutTitleOrYlabel) {
  PlotSpec s;
  s.output = "o.svg";
  s.format = ImageFormat::Svg;
  s.xlabel = "t [s]";
  s.width = 640;
  s.height = 480;
  s.lines = {{"a.csv", 3, "x", false}};
  const std::string g = gnuplot_script(s);
  EXPECT_NE(g.find("set terminal svg size 640,480 noenhanced"), std::string::npos);
  EXPECT_EQ(g.find("pngcairo"), std::string::npos);
  EXPECT_EQ(g.find("set title"), std::string::npos);
  EXPECT_EQ(g.find("set ylabel"), std::string::npos);
  EXPECT_NE(g.find("plot 'a.csv' skip 1 using 1:4 with lines linetype 1 title 'x'\n"), std::string::npos);
}

TEST(PlotSpec, AxisRangesAreMinMaxWithEitherSideOptional) {
  PlotOptions o;
  o.output = "out.png";
  o.xrange = "0.5:";
  o.yrange = "-250:250";
  const PlotSpec s = make_plot_spec({joints("a/joints.csv")}, o);
  EXPECT_EQ(s.xmin, 0.5);
  EXPECT_FALSE(s.xmax.has_value());
  EXPECT_EQ(s.ymin, -250.0);
  EXPECT_EQ(s.ymax, 250.0);
  const std::string g = gnuplot_script(s);
  EXPECT_NE(g.find("set xrange [0.5:*]\n"), std::string::npos) << g;
  EXPECT_NE(g.find("set yrange [-250:250]\n"), std::string::npos) << g;
  PlotOptions plain;
  plain.output = "o.png";
  EXPECT_EQ(gnuplot_script(make_plot_spec({joints("a/joints.csv")}, plain)).find("range"), std::string::npos);
  for (const char* bad : {"1", "a:2", "2:1", "1:2:3", "nan:1"}) {
    o.xrange = bad;
    EXPECT_THROW(make_plot_spec({joints("a/joints.csv")}, o), InputError) << bad;
  }
}

}  // namespace
}  // namespace blocksim::metrics
