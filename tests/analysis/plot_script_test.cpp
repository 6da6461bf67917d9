// Lines, legend names, axis labels and the gnuplot script text of `blocksim plot`.
#include "analysis/plot_script.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/support/error_text.hpp"
#include "util/input_error.hpp"

namespace blocksim::analysis {
namespace {

PlotInput table(const std::string& file, const std::string& header, FirstColumn first = FirstColumn::Time) {
  std::string row = "0";  // one row of zeros, as wide as the header
  for (long i = 0; i < std::count(header.begin(), header.end(), ','); ++i) row += ",0";
  return {parse_csv_table(header + "\n" + row + "\n", file, first), {}};
}

PlotLine line(const std::string& file, std::size_t column, const std::string& title, int colour,
              bool dashed = false) {
  return {.file = file, .column = column, .title = title, .colour = colour, .dashed = dashed};
}

// The single panel of a spec (make_plot_spec without --panels or --zoom draws one).
const PlotPanel& only(const PlotSpec& s) {
  EXPECT_EQ(s.panels.size(), 1u);
  return s.panels.at(0);
}

// The InputError make_plot_spec throws, formatted ("" when it makes a spec).
std::string error_of(const std::vector<PlotInput>& inputs, const PlotOptions& o) {
  return testing::error_text([&] { make_plot_spec(inputs, o); });
}

PlotInput joints(const std::string& file, std::vector<std::string> columns = {}) {
  return {parse_csv_table("t,q1[rad],q1_ref[rad],tau1[Nm]\n0,0,1,2\n1,1,1,2\n", file), std::move(columns)};
}

TEST(PlotSpec, OneFileNamesColumnsAndPutsTheCommonUnitOnTheAxis) {
  PlotOptions o;
  o.output = "out.png";
  o.columns = {"q1", "q1_ref"};
  const PlotSpec s = make_plot_spec({joints("a/joints.csv")}, o);
  ASSERT_EQ(only(s).lines.size(), 2u);
  EXPECT_EQ(only(s).lines[0].title, "q1");
  EXPECT_EQ(only(s).lines[0].column, 1u);
  EXPECT_FALSE(only(s).lines[0].dashed);
  EXPECT_EQ(only(s).lines[1].title, "q1_ref");
  EXPECT_TRUE(only(s).lines[1].dashed);
  EXPECT_EQ(only(s).ylabel, "q1, q1_ref [rad]");
  EXPECT_EQ(only(s).xlabel, "t [s]");
  EXPECT_EQ(s.format, ImageFormat::Png);
}

TEST(PlotSpec, MixedUnitsGoIntoTheLegend) {
  PlotOptions o;
  o.output = "out.svg";
  const PlotSpec s = make_plot_spec({joints("joints.csv")}, o);
  ASSERT_EQ(only(s).lines.size(), 3u);
  EXPECT_EQ(only(s).lines[0].title, "q1 [rad]");
  EXPECT_EQ(only(s).lines[2].title, "tau1 [Nm]");
  EXPECT_EQ(only(s).ylabel, "q1, q1_ref, tau1");
  EXPECT_EQ(s.format, ImageFormat::Svg);
}

TEST(PlotSpec, SeveralFilesAreToldApartByTheirFolders) {
  PlotOptions o;
  o.output = "cmp.png";
  o.columns = {"q1"};
  const PlotSpec s = make_plot_spec(
      {joints("out/pid/joints.csv"), joints("out/smc/joints.csv"), joints("out/ismc/other.csv")}, o);
  ASSERT_EQ(only(s).lines.size(), 3u);
  EXPECT_EQ(only(s).lines[0].title, "pid/joints: q1");
  EXPECT_EQ(only(s).lines[1].title, "smc/joints: q1");
  EXPECT_EQ(only(s).lines[2].title, "ismc/other: q1");
  EXPECT_EQ(only(s).lines[1].file, "out/smc/joints.csv");
  const PlotSpec stems = make_plot_spec({joints("pid.csv"), joints("smc.csv")}, o);
  EXPECT_EQ(only(stems).lines[0].title, "pid: q1");
}

TEST(PlotSpec, LabelsPerFileOrPerLine) {
  PlotOptions o;
  o.output = "cmp.png";
  o.columns = {"q1", "q1_ref"};
  o.labels = {"PID", "SMC"};
  const PlotSpec per_file = make_plot_spec({joints("a.csv"), joints("b.csv")}, o);
  EXPECT_EQ(only(per_file).lines[0].title, "PID: q1");
  EXPECT_EQ(only(per_file).lines[3].title, "SMC: q1_ref");
  o.labels = {"a", "b", "c", "d"};
  const PlotSpec per_line = make_plot_spec({joints("a.csv"), joints("b.csv")}, o);
  EXPECT_EQ(only(per_line).lines[2].title, "c");
  o.columns = {"q1"};
  o.labels = {"PID", "SMC"};
  EXPECT_EQ(only(make_plot_spec({joints("a.csv"), joints("b.csv")}, o)).lines[1].title, "SMC");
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
  EXPECT_EQ(only(s).xlabel, "time");
  EXPECT_EQ(only(s).ylabel, "angle");
  EXPECT_EQ(s.title, "T");
  EXPECT_EQ(s.format, ImageFormat::Png);
}

TEST(PlotSpec, TimeUnitFromTheHeader) {
  PlotOptions o;
  o.output = "x.png";
  EXPECT_EQ(only(make_plot_spec({table("m.csv", "t[ms],a")}, o)).xlabel, "t [ms]");
  EXPECT_EQ(only(make_plot_spec({table("m.csv", "t,a")}, o)).ylabel, "a");
}

TEST(PlotSpec, Errors) {
  PlotOptions o;
  o.output = "x.jpg";
  EXPECT_EQ(error_of({joints("j.csv")}, o),
            "x.jpg: error: unsupported image type '.jpg': the output must end in .png or .svg");
  o.output = "x.png";
  o.columns = {"q2"};
  EXPECT_EQ(error_of({joints("j.csv")}, o),
            "j.csv:1:1: error: no column 'q2' in the header\nj.csv:1:1: note: did you mean 'q1'?");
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
  PlotPanel p;
  p.xlabel = "t [s]";
  p.ylabel = "q1 [rad]";
  p.lines = {line("a.csv", 1, "q1", 1), line("a.csv", 2, "q1_ref", 0, true), line("b.csv", 1, "b: q1", 2)};
  s.panels = {p};
  EXPECT_EQ(gnuplot_script(s),
            "# written by blocksim plot\n"
            "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
            "  set terminal pngcairo size 900,540 noenhanced font 'sans,11' linewidth 1.5\n"
            "} else {\n"
            "  set terminal png size 900,540 noenhanced\n"
            "}\n"
            "set output 'o''ut.png'\n"
            "set datafile separator ','\n"
            "set grid\n"
            // In pixels of 900 x 540: 78 left, 22 right, 50 below; above, 34 for the title, 34 for the one
            // row of legend (3 entries of at most 6 characters fit 800 px) and 4 over the panel.
            "set multiplot layout 1,1 rowsfirst margins 0.0867,0.9756,0.0926,0.8667 spacing 0,0.0963\n"
            "set label 1001 'Step' at screen 0.5,0.9667 center font ',13'\n"
            "unset title\n"
            "set xlabel 't [s]'\n"
            "set ylabel 'q1 [rad]'\n"
            "set key at screen 0.5,0.937 center top horizontal box maxcols 3 width 1\n"
            "set autoscale x\n"
            "set autoscale xfixmin\n"
            "set autoscale xfixmax\n"
            "set autoscale y\n"
            "unset logscale y\n"
            "set format y '% h'\n"
            "set offsets 0, 0, graph 0.05, graph 0.05\n"
            "plot 'a.csv' skip 1 using 1:2 with lines linetype 1 title 'q1', \\\n"
            "     'a.csv' skip 1 using 1:3 with lines linecolor rgb 'black' dashtype 2 title 'q1_ref', \\\n"
            "     'b.csv' skip 1 using 1:2 with lines linetype 2 title 'b: q1'\n"
            "unset label 1001\n"
            "unset multiplot\n"
            "unset output\n");
}

TEST(GnuplotScript, SvgScriptWithoutTitleOrYlabel) {
  PlotSpec s;
  s.output = "o.svg";
  s.format = ImageFormat::Svg;
  s.width = 640;
  s.height = 480;
  PlotPanel p;
  p.xlabel = "t [s]";
  p.lines = {line("a.csv", 3, "x", 1)};
  s.panels = {p};
  const std::string g = gnuplot_script(s);
  EXPECT_NE(g.find("set terminal svg size 640,480 noenhanced"), std::string::npos);
  EXPECT_EQ(g.find("pngcairo"), std::string::npos);
  EXPECT_EQ(g.find("\nset title"), std::string::npos);
  EXPECT_EQ(g.find("set label 1001"), std::string::npos);  // no figure title
  EXPECT_NE(g.find("\nunset title\n"), std::string::npos);
  EXPECT_NE(g.find("\nset ylabel ''\n"), std::string::npos);
  EXPECT_NE(g.find("plot 'a.csv' skip 1 using 1:4 with lines linetype 1 title 'x'\n"), std::string::npos);
}

TEST(PlotSpec, AxisRangesAreMinMaxWithEitherSideOptional) {
  PlotOptions o;
  o.output = "out.png";
  o.xrange = "0.5:";
  o.yrange = "-250:250";
  const PlotSpec s = make_plot_spec({joints("a/joints.csv")}, o);
  EXPECT_EQ(only(s).xmin, 0.5);
  EXPECT_FALSE(only(s).xmax.has_value());
  EXPECT_EQ(only(s).ymin, -250.0);
  EXPECT_EQ(only(s).ymax, 250.0);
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

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The Figure 5 case that once gave 16 legend entries: four files, one column asked of each, draw four lines
// with four legend titles.
TEST(PlotSpec, AColumnNamedPerFileIsOneLine) {
  PlotOptions o;
  o.output = "fig5.png";
  o.labels = {"PID", "SMC", "ISMC", "reference"};
  const PlotSpec s =
      make_plot_spec({joints("pid/joints.csv", {"q1"}), joints("smc/joints.csv", {"q1"}),
                      joints("ismc/joints.csv", {"q1"}), joints("ismc/joints.csv", {"q1_ref"})},
                     o);
  ASSERT_EQ(only(s).lines.size(), 4u);
  EXPECT_EQ(only(s).lines[3].title, "reference");
  EXPECT_TRUE(only(s).lines[3].dashed);
  EXPECT_EQ(only(s).lines[3].column, 2u);
  const std::string g = gnuplot_script(s);
  EXPECT_EQ(count(g, " skip 1 using "), 4u) << g;
  EXPECT_EQ(count(g, " title '"), 4u) << g;
  EXPECT_EQ(count(g, "notitle"), 0u) << g;
  // Without labels, each line is named by its file and column.
  o.labels.clear();
  const PlotSpec named =
      make_plot_spec({joints("pid/joints.csv", {"q1"}), joints("smc/joints.csv", {"q1"})}, o);
  EXPECT_EQ(only(named).lines[1].title, "smc/joints: q1");
}

TEST(PlotSpec, PanelsHoldOneQuantityEachWithItsReferenceAndOneLegend) {
  const auto three = [](const std::string& file) {
    return table(file, "t,q1[rad],q1_ref[rad],q2[rad],q2_ref[rad]");
  };
  PlotOptions o;
  o.output = "fig5.png";
  o.panels = true;
  o.columns = {"q1", "q2", "q1_ref"};
  const PlotSpec s = make_plot_spec({three("pid.csv"), three("smc.csv")}, o);
  ASSERT_EQ(s.panels.size(), 2u);  // q1 (with q1_ref) and q2
  EXPECT_EQ(s.columns, 1);
  const PlotPanel& q1 = s.panels[0];
  ASSERT_EQ(q1.lines.size(), 4u);  // pid q1, pid q1_ref, smc q1, smc q1_ref
  EXPECT_EQ(q1.ylabel, "q1 [rad]");
  EXPECT_TRUE(q1.show_key);
  EXPECT_EQ(q1.lines[0].title, "pid");
  EXPECT_EQ(q1.lines[1].title, "reference");
  EXPECT_EQ(q1.lines[2].title, "smc");
  EXPECT_EQ(q1.lines[3].title, "");  // smc's reference: the legend has one "reference"
  const PlotPanel& q2 = s.panels[1];
  ASSERT_EQ(q2.lines.size(), 2u);
  EXPECT_FALSE(q2.show_key);
  EXPECT_EQ(q2.ylabel, "q2 [rad]");
  // A file keeps its colour in every panel; the legend is the first panel's only.
  EXPECT_EQ(q2.lines[0].colour, q1.lines[0].colour);
  EXPECT_EQ(q2.lines[1].colour, q1.lines[2].colour);
  EXPECT_NE(q1.lines[0].colour, q1.lines[2].colour);
  EXPECT_TRUE(q2.lines[0].title.empty());
  const std::string g = gnuplot_script(s);
  EXPECT_NE(g.find("set multiplot layout 2,1 rowsfirst margins "), std::string::npos) << g;
  EXPECT_EQ(count(g, "\nplot "), 2u) << g;
  EXPECT_EQ(count(g, " skip 1 using "), 6u) << g;
  EXPECT_EQ(count(g, " title '"), 3u) << g;
  EXPECT_EQ(count(g, "set key at screen"), 1u) << g;
  EXPECT_EQ(count(g, "unset key"), 1u) << g;
  // Only the bottom row carries the x label.
  EXPECT_EQ(count(g, "set xlabel 't [s]'"), 1u) << g;
  EXPECT_NE(g.find("unset multiplot\nunset output\n"), std::string::npos) << g;
  EXPECT_EQ(s.height, 110 + 260 * 2);
}

TEST(PlotSpec, ZoomPutsTheSamePanelOverAShorterRangeBesideIt) {
  PlotOptions o;
  o.output = "z.png";
  o.columns = {"q1"};
  o.zoom = "0:0.5";
  const PlotSpec s = make_plot_spec({joints("a.csv"), joints("b.csv")}, o);
  ASSERT_EQ(s.panels.size(), 2u);
  EXPECT_EQ(s.columns, 2);
  EXPECT_FALSE(s.panels[0].xmax.has_value());
  EXPECT_EQ(s.panels[1].xmin, 0.0);
  EXPECT_EQ(s.panels[1].xmax, 0.5);
  EXPECT_EQ(s.panels[1].lines.size(), s.panels[0].lines.size());
  const std::string g = gnuplot_script(s);
  EXPECT_NE(g.find("set multiplot layout 1,2 "), std::string::npos) << g;
  EXPECT_NE(g.find("set xrange [0:0.5]\n"), std::string::npos) << g;
  EXPECT_EQ(count(g, " title '"), 2u) << g;  // the legend once
  o.zoom = "1";
  EXPECT_THROW(make_plot_spec({joints("a.csv")}, o), InputError);
}

// Each panel's y extent is that of its lines' data over its own x range (a zoom panel's over the zoom), as
// drawn (|y| without zeros on a log axis).
TEST(PlotSpec, PanelsKnowTheirDataExtent) {
  const PlotInput in = {parse_csv_table("t,a,b\n0,-3,0\n1,2,5\n2,40,-7\n", "e.csv"), {}};
  PlotOptions o;
  o.output = "e.png";
  o.columns = {"a", "b"};
  o.zoom = "0:1";
  o.panels = true;
  const PlotSpec s = make_plot_spec({in}, o);
  ASSERT_EQ(s.panels.size(), 4u);  // a, a over 0..1, b, b over 0..1
  EXPECT_EQ(s.panels[0].data_ymin, -3);
  EXPECT_EQ(s.panels[0].data_ymax, 40);
  EXPECT_EQ(s.panels[1].data_ymin, -3);
  EXPECT_EQ(s.panels[1].data_ymax, 2);
  EXPECT_EQ(s.panels[2].data_ymin, -7);
  EXPECT_EQ(s.panels[2].data_ymax, 5);
  EXPECT_EQ(s.panels[3].data_ymin, 0);
  EXPECT_EQ(s.panels[3].data_ymax, 5);
  o.zoom.clear(), o.panels = false, o.log_y = true;
  const PlotSpec l = make_plot_spec({in}, o);
  EXPECT_EQ(only(l).data_ymin, 2);
  EXPECT_EQ(only(l).data_ymax, 40);  // |y|, the zero left out
}

// The room left of the axes holds the tick labels and the y label: by hand, gnuplot puts ticks 5e+05 apart on
// data within +-1.5e6 (5 % added above and below: a range of 3.3e6, 1e6 times 3.3, about 6 ticks a decade
// with its guide of 20, so half-decades) from -2e+06 to 2e+06, the widest label "-1.5e+06" of 8 characters:
// 9 px each, and 32 px for the label beside them, 104 px of 900 (0.1156); 22 without a y label (94 px,
// 0.1044). Five-character ticks keep the 78 px (0.0867).
TEST(GnuplotScript, LeftMarginGrowsWithTheTickLabelsAndTheYLabel) {
  PlotSpec s;
  s.output = "m.png";
  PlotPanel p;
  p.ylabel = "tau_2 [N m]";
  p.lines = {line("a.csv", 1, "", 1)};
  s.panels = {p};
  const auto margins = [&] {
    const std::string g = gnuplot_script(s);
    const size_t at = g.find(" margins ");
    return at == std::string::npos ? std::string() : g.substr(at + 9, g.find(',', at) - at - 9);
  };
  EXPECT_EQ(margins(), "0.0867");  // no extent known
  s.panels[0].data_ymin = -1500, s.panels[0].data_ymax = 1500;  // ticks -2000 ... 2000: five characters
  EXPECT_EQ(margins(), "0.0867");
  s.panels[0].data_ymin = -1.5e6, s.panels[0].data_ymax = 1.5e6;
  EXPECT_EQ(margins(), "0.1156");
  s.panels[0].ylabel.clear();
  EXPECT_EQ(margins(), "0.1044");
  // Limits given replace the data's: [-0.0015, 0.0015] has ticks 0.0005 apart, "-0.0015" 7 characters.
  s.panels[0].ylabel = "q_2 [rad]";
  s.panels[0].ymin = -0.0015, s.panels[0].ymax = 0.0015;
  EXPECT_EQ(margins(), "0.1056");  // 9 * 7 + 32 = 95 px of 900
  // A log axis writes 1e+03: five characters.
  s.panels[0].log_y = true;
  EXPECT_EQ(margins(), "0.0867");
}

// With columns of panels, the first column's room is the left margin and the others' the spacing.
TEST(GnuplotScript, ColumnSpacingHoldsTheRightColumnsTicks) {
  PlotSpec s;
  s.output = "z.png";
  s.columns = 2;
  PlotPanel left, right;
  left.ylabel = "q_2 [rad]";
  left.lines = right.lines = {line("a.csv", 1, "", 1)};
  right.ymin = -0.0015, right.ymax = 0.0015;  // "-0.0015", no y label: 9 * 7 + 22 = 85 px
  s.panels = {left, right};
  const std::string g = gnuplot_script(s);
  EXPECT_NE(g.find(" margins 0.0867,0.9756,"), std::string::npos) << g;
  EXPECT_NE(g.find(" spacing 0.0944,"), std::string::npos) << g;
}

TEST(PlotSpec, AnyColumnOnTheXAxis) {
  PlotOptions o;
  o.output = "conv.png";
  o.x = "iteration";
  o.log_y = true;
  const PlotInput conv = table("tune/convergence.csv", "iteration,best,mean", FirstColumn::Any);
  const PlotSpec s = make_plot_spec({conv}, o);
  ASSERT_EQ(only(s).lines.size(), 2u);  // every column but x
  EXPECT_EQ(only(s).xlabel, "iteration");
  EXPECT_EQ(only(s).lines[0].x_column, 0u);
  EXPECT_EQ(only(s).lines[0].column, 1u);
  EXPECT_TRUE(only(s).log_y);
  const std::string g = gnuplot_script(s);
  EXPECT_NE(g.find("set logscale y\n"), std::string::npos) << g;
  EXPECT_NE(g.find("set offsets 0, 0, 0, 0\n"), std::string::npos) << g;  // no decades of padding
  // Zero has no logarithm: a column on a log axis is drawn as its magnitude, zeros left out.
  EXPECT_NE(g.find("using 1:(abs($2) > 0 ? abs($2) : NaN) with lines"), std::string::npos) << g;
  o.x = "mean";
  o.log_y = false;
  const PlotSpec by_mean = make_plot_spec({conv}, o);
  EXPECT_EQ(only(by_mean).lines[0].x_column, 2u);
  EXPECT_NE(gnuplot_script(by_mean).find("using 3:1 with lines"), std::string::npos);
  o.x = "iteraton";
  EXPECT_EQ(error_of({conv}, o),
            "tune/convergence.csv:1:1: error: no column 'iteraton' in the header\n"
            "tune/convergence.csv:1:1: note: did you mean 'iteration'?");
  o.x = "best";
  o.columns = {"best"};
  EXPECT_THROW(make_plot_spec({conv}, o), InputError);  // the x axis is no line
}

TEST(GnuplotScript, ConstantsAreHorizontalLines) {
  PlotSpec s;
  s.output = "tau.png";
  PlotPanel p;
  p.xlabel = "t [s]";
  p.lines = {line("a.csv", 1, "SMC", 2)};
  PlotLine limit;
  limit.constant = 97.6;
  limit.title = "drive limit";
  limit.dashed = true;
  p.lines.push_back(limit);
  limit.constant = -97.6;
  limit.title.clear();
  p.lines.push_back(limit);
  s.panels = {p};
  const std::string g = gnuplot_script(s);
  EXPECT_NE(g.find(", \\\n     97.6 with lines linecolor rgb 'black' dashtype 2 title 'drive limit', \\\n"
                   "     -97.6 with lines linecolor rgb 'black' dashtype 2 notitle\n"),
            std::string::npos)
      << g;
}

}  // namespace
}  // namespace blocksim::analysis
