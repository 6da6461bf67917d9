#pragma once
// `blocksim plot`: which lines to draw from which scope files, how to name them, and the gnuplot script that
// draws them. Pure text generation, so it is tested without running gnuplot (gnuplot.hpp runs it).
//
// Conventions:
// - Time on x, labelled "t [s]" (or the unit written on the t header). One line per selected column per file.
// - A header's unit (`tau1[Nm]` or `tau1 (Nm)`, see column_name.hpp) goes on the y axis when all lines share
// it;
//   otherwise each legend entry carries its own unit.
// - One file: the legend names the column. Several files: "<file>: <column>", where <file> is the file's
// stem,
//   lengthened with parent folders until the files are told apart (pid/joints vs smc/joints). --labels
//   replaces the names: one label per line, or one per file (then ": <column>" is added when a file shows
//   several columns).
// - Reference columns (`*_ref`) are drawn dashed.
#include <optional>
#include <string>
#include <vector>

#include "analysis/csv_table.hpp"

namespace blocksim::metrics {

enum class ImageFormat { Png, Svg };

struct PlotOptions {
  std::string output;                 // FILE.png or FILE.svg
  std::vector<std::string> columns;   // empty: every column but t, in each file
  std::vector<std::string> labels;    // empty: names from files and columns
  std::string title, xlabel, ylabel;  // empty: none / derived from the headers
  std::string xrange, yrange;         // "MIN:MAX" (either may be empty: automatic); empty: automatic
  int width = 900, height = 540;      // pixels (SVG: user units)
};

struct PlotLine {
  std::string file;        // path as given (gnuplot reads it)
  std::size_t column = 0;  // 0-based column index in that file (t is 0)
  std::string title;       // legend entry
  bool dashed = false;
};

struct PlotSpec {
  std::string output;
  ImageFormat format = ImageFormat::Png;
  std::string title, xlabel, ylabel;
  std::optional<double> xmin, xmax, ymin, ymax;  // axis limits; unset: automatic
  int width = 900, height = 540;
  std::vector<PlotLine> lines;
};

// From the output's extension (.png/.svg, any case); InputError at the output path otherwise.
ImageFormat image_format_for(const std::string& output);

// Chooses lines, legend names and axis labels. tables[i].file is the path gnuplot will read. Throws
// InputError for an unknown column (at that file's header), a wrong number of labels, or nothing to draw.
PlotSpec make_plot_spec(const std::vector<Table>& tables, const PlotOptions& options);

// The gnuplot script drawing `spec`: prefers the pngcairo terminal and falls back to libgd's png when gnuplot
// was built without cairo; plain SVG for .svg. Text is set `noenhanced` so `q1_ref` is not read as a
// subscript.
std::string gnuplot_script(const PlotSpec& spec);

// A gnuplot single-quoted string literal ('' stands for a quote inside it).
std::string gnuplot_quote(const std::string& text);

}  // namespace blocksim::metrics
