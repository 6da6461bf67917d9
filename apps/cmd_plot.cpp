// `blocksim plot FILE[:COL,COL]… -o FILE.png|.svg [--columns a,b] [--x COL] [--panels] [--zoom MIN:MAX]
// [--logy] [--labels …] [--title …] [--xlabel …] [--ylabel …]`: line plots of CSV files through gnuplot.
// Naming, panel and unit conventions: analysis/plot_script.hpp.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "logio/log_reader.hpp"
#include "util/csv_table.hpp"
#include "analysis/gnuplot.hpp"
#include "analysis/plot_script.hpp"
#include "apps/commands.hpp"
#include "util/input_error.hpp"

namespace blocksim::apps {

namespace {
struct PlotArgs {
  std::vector<std::string> csv;
  analysis::PlotOptions options;
  std::string script_out;
};

// "FILE" or "FILE:COL,COL" (columns of that file alone). A name that is an existing file is a file, so a
// path with a colon in it still works.
std::pair<std::string, std::vector<std::string>> split_file_columns(const std::string& arg) {
  std::error_code ec;
  const size_t colon = arg.rfind(':');
  if (colon == std::string::npos || colon == 0 || std::filesystem::exists(arg, ec)) return {arg, {}};
  std::vector<std::string> columns;
  const std::string list = arg.substr(colon + 1);
  for (size_t start = 0;;) {
    const size_t comma = list.find(',', start);
    columns.push_back(list.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (const auto& c : columns)
    if (c.empty())
      throw InputError({"<command line>", 0, 0}, "'" + arg + "': an empty column name after ':'");
  return {arg.substr(0, colon), columns};
}

int run_plot(const PlotArgs& a) {
  analysis::PlotSpec spec;
  try {
    std::vector<analysis::PlotInput> inputs;
    const auto first = a.options.x.empty() ? FirstColumn::Time : FirstColumn::Any;
    for (const auto& arg : a.csv) {
      const auto [file, columns] = split_file_columns(arg);
      inputs.push_back({read_log_table(file, first), columns});
      if (inputs.back().table.rows == 0) throw InputError({file, 1, 1}, "no data rows to plot");
    }
    spec = analysis::make_plot_spec(inputs, a.options);
  } catch (const InputError& e) {
    std::cerr << e.formatted() << "\n";
    return 2;
  }
  const std::string script = analysis::gnuplot_script(spec);
  if (!a.script_out.empty()) {
    std::ofstream(a.script_out) << script;
  }
  const std::filesystem::path out(spec.output);
  std::error_code ec;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
  std::filesystem::remove(out, ec);  // so a stale picture is not mistaken for a new one

  const analysis::GnuplotRun run = analysis::run_gnuplot(script);
  using Status = analysis::GnuplotRun::Status;
  if (run.status == Status::NotFound) {
    std::cerr
        << "error: cannot run gnuplot (" << run.messages << "); blocksim plot draws through gnuplot\n"
        << "note: install it (Debian/Ubuntu: apt-get install gnuplot-nox) and make sure it is on PATH\n";
    return 2;
  }
  if (run.status == Status::Failed) {
    std::cerr << "error: gnuplot failed with exit status " << run.exit_code << ":\n" << run.messages;
    if (!run.messages.empty() && run.messages.back() != '\n') std::cerr << "\n";
    return 2;
  }
  if (!std::filesystem::exists(out, ec) || std::filesystem::file_size(out, ec) == 0) {
    std::cerr << spec.output << ": error: gnuplot finished but wrote no picture\n";
    if (!run.messages.empty()) std::cerr << run.messages;
    return 2;
  }
  return 0;
}
}  // namespace

void add_plot_command(CLI::App& app, int& status) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Line plots of CSV files (through gnuplot): lines overlaid, or one panel per quantity");
  cmd->add_option("csv", args->csv,
                  "CSV files (header t,<label>,...), each FILE or FILE:COL,COL (those columns of that file)")
      ->required();
  cmd->add_option("-o,--output", args->options.output, "Picture to write: FILE.png or FILE.svg")->required();
  cmd->add_option("--columns", args->options.columns, "Columns to draw from each file (default: all)")
      ->delimiter(',');
  cmd->add_option("--labels", args->options.labels, "Legend entries: one per line, or one per file")
      ->delimiter(',');
  cmd->add_option("--x", args->options.x,
                  "x-axis column in every file (default: the first, t; then the first may be anything)");
  cmd->add_flag("--panels", args->options.panels,
                "One panel per column name, stacked, one line per file in each (the legend drawn once)");
  cmd->add_option("--zoom", args->options.zoom,
                  "Beside each panel, the same over this x range MIN:MAX (the transient of a long run)");
  cmd->add_flag("--logy", args->options.log_y, "Logarithmic y axis (a column is drawn as its magnitude)");
  cmd->add_option("--title", args->options.title, "Plot title");
  cmd->add_option("--xlabel", args->options.xlabel, "x-axis label (default: t [s])");
  cmd->add_option("--ylabel", args->options.ylabel,
                  "y-axis label (default: from the column names and units)");
  cmd->add_option("--xrange", args->options.xrange, "x-axis limits MIN:MAX (either may be left out: 0.5:)");
  cmd->add_option("--yrange", args->options.yrange, "y-axis limits MIN:MAX (either may be left out: :250)");
  cmd->add_option("--width", args->options.width, "Width in pixels")
      ->default_val(900)
      ->check(CLI::Range(100, 10000));
  cmd->add_option("--height", args->options.height,
                  "Height in pixels (default: 540, or 110 + 260 per row of panels)")
      ->check(CLI::Range(100, 10000));
  cmd->add_option("--script", args->script_out, "Also write the gnuplot script to this file");
  cmd->callback([args, &status] { status = run_plot(*args); });
}

}  // namespace blocksim::apps
