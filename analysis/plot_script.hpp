#pragma once
// `blocksim plot` and the study figures: which lines to draw from which CSV files, in which panels, how to
// name them, and the gnuplot script that draws them. Pure text generation, so it is tested without running
// gnuplot (gnuplot.hpp runs it).
//
// Conventions of make_plot_spec (the `blocksim plot` command):
// - Each input is a file with the columns asked for it (`FILE:COL,COL` on the command line), or else the
//   --columns list, or else every column but the first. One input column is one line and one legend entry.
// - x is the first column (t), or the column named by --x in every file; its header (and unit) labels the
// axis.
// - A header's unit (`tau1[Nm]` or `tau1 (Nm)`, see column_name.hpp) goes on the y axis when all lines share
//   it; otherwise each legend entry carries its own unit.
// - One file: the legend names the column. Several files: "<file>: <column>", where <file> is the file's
//   stem, lengthened with parent folders until the files are told apart (pid/joints vs smc/joints). --labels
//   replaces the names: one label per line, or one per input (then ": <column>" is added when an input shows
//   several columns).
// - --panels: one panel per column name (stacked, sharing the legend), the lines of that name from every file
//   in it, each file in the same colour in every panel; --zoom MIN:MAX adds a column of panels over that x
//   range beside them (the transient of a long run).
// - Reference columns (`*_ref`) are drawn as black dashes.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "util/csv_table.hpp"

namespace blocksim::analysis {

enum class ImageFormat { Png, Svg };

struct PlotInput {
  Table table;                       // table.file is the path gnuplot will read
  std::vector<std::string> columns;  // empty: PlotOptions::columns, or every column but the first
};

struct PlotOptions {
  std::string output;                 // FILE.png or FILE.svg
  std::vector<std::string> columns;   // for inputs without their own; empty: every column but x
  std::vector<std::string> labels;    // empty: names from files and columns
  std::string x;                      // x column in every file; empty: the first (t)
  std::string title, xlabel, ylabel;  // empty: none / derived from the headers
  std::string xrange, yrange;         // "MIN:MAX" (either may be empty: automatic); empty: automatic
  std::string zoom;                   // "MIN:MAX": a second column of panels over this x range; empty: none
  bool log_y = false;
  bool panels = false;  // one panel per column name
  int width = 900;      // pixels (SVG: user units)
  int height = 0;       // 0: 540 for one row of panels, else 110 + 260 per row
};

// Every member has a default (the `{}`s say so to GCC), so a designated initializer names only what it sets.
struct PlotLine {
  std::string file{};        // path as given (gnuplot reads it); empty for a constant
  std::size_t x_column = 0;  // 0-based column indices in that file
  std::size_t column = 0;
  std::optional<double> constant{};  // a horizontal line at this value instead of a column (a drive limit)
  std::string title{};               // legend entry; empty: none
  int colour = 0;                    // 0: black; k > 0: gnuplot's linetype k (the same k is the same colour)
  bool dashed = false;
  bool magnitude = false;  // plot |y| (an error on a log axis); zero is left out
};

struct PlotPanel {
  std::string title, xlabel, ylabel;
  std::optional<double> xmin, xmax, ymin, ymax;  // axis limits; unset: automatic
  bool log_y = false;
  bool log_x = false;    // a frequency axis (Bode)
  bool show_key = true;  // with several panels, the legend is drawn once, above them all, from this one
  std::vector<PlotLine> lines;
  // The lines' y values over the panel's x range (widen_y_extent): where automatic y limits fall, so how wide
  // the tick labels are and how much room the panel needs left of its axis. Unset: five-character ticks.
  std::optional<double> data_ymin{}, data_ymax{};
};

struct PlotSpec {
  std::string output;
  ImageFormat format = ImageFormat::Png;
  std::string title;
  int width = 900, height = 540;
  int columns = 1;  // panels per row; panels fill rows left to right
  std::vector<PlotPanel> panels;
};

// The height in pixels of a picture with `rows` rows of panels: 540 for one, else 110 (title, legend, x
// label)
// + 260 a row.
int picture_height(int rows);

// From the output's extension (.png/.svg, any case); InputError at the output path otherwise.
ImageFormat image_format_for(const std::string& output);

// "MIN:MAX" with either side empty (automatic), as gnuplot's set xrange [MIN:MAX]; an InputError at `where`
// naming `option` otherwise.
void parse_range(const std::string& text, const std::string& option, const std::string& where,
                 std::optional<double>& lo, std::optional<double>& hi);

// Widens p's data_ymin/data_ymax by the values `y` of line `l` (as drawn: |y| and no zeros for a magnitude)
// whose `x` is inside the panel's x limits.
void widen_y_extent(PlotPanel& p, const PlotLine& l, std::span<const double> x, std::span<const double> y);

// Chooses panels, lines, legend names and axis labels, and each panel's y extent. Throws InputError for an
// unknown column (at that file's header), a wrong number of labels, or nothing to draw.
PlotSpec make_plot_spec(const std::vector<PlotInput>& inputs, const PlotOptions& options);

// The gnuplot script drawing `spec`: prefers the pngcairo terminal and falls back to libgd's png when gnuplot
// was built without cairo; plain SVG for .svg. Text is set `noenhanced` so `q1_ref` is not read as a
// subscript. The panels are one multiplot of equal panels, the x label under the bottom row, the title and
// then one legend above them all (from the panel with show_key). The room left of the first column and
// between columns holds the widest tick labels (from each panel's y limits or data extent) and the y label,
// at least 78 px.
std::string gnuplot_script(const PlotSpec& spec);

// A gnuplot single-quoted string literal ('' stands for a quote inside it).
std::string gnuplot_quote(const std::string& text);

}  // namespace blocksim::analysis
