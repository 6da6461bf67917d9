// `blocksim plot CSV… -o FILE.png|.svg [--columns a,b] [--labels …] [--title …] [--xlabel …] [--ylabel …]`:
// line plots of scope files through gnuplot. Naming and unit conventions: analysis/plot_script.hpp.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "analysis/csv_table.hpp"
#include "analysis/gnuplot.hpp"
#include "analysis/plot_script.hpp"
#include "apps/commands.hpp"
#include "util/input_error.hpp"

namespace blocksim::cli {

namespace {
struct PlotArgs {
  std::vector<std::string> csv;
  metrics::PlotOptions options;
  std::string script_out;
};

int run_plot(const PlotArgs& a) {
  metrics::PlotSpec spec;
  try {
    std::vector<metrics::Table> tables;
    for (const auto& file : a.csv) {
      tables.push_back(metrics::read_csv_table(file));
      if (tables.back().rows == 0) throw InputError({file, 1, 1}, "no data rows to plot");
    }
    spec = metrics::make_plot_spec(tables, a.options);
  } catch (const InputError& e) {
    std::cerr << e.formatted() << "\n";
    return 2;
  }
  const std::string script = metrics::gnuplot_script(spec);
  if (!a.script_out.empty()) {
    std::ofstream(a.script_out) << script;
  }
  const std::filesystem::path out(spec.output);
  std::error_code ec;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), ec);
  std::filesystem::remove(out, ec);  // so a stale picture is not mistaken for a new one

  const metrics::GnuplotRun run = metrics::run_gnuplot(script);
  using Status = metrics::GnuplotRun::Status;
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
  CLI::App* cmd =
      app.add_subcommand("plot", "Line plots of scope CSV files (through gnuplot); several files overlay");
  cmd->add_option("csv", args->csv, "Scope CSV files (header t,<label>,...)")->required();
  cmd->add_option("-o,--output", args->options.output, "Picture to write: FILE.png or FILE.svg")->required();
  cmd->add_option("--columns", args->options.columns, "Columns to draw from each file (default: all)")
      ->delimiter(',');
  cmd->add_option("--labels", args->options.labels, "Legend entries: one per line, or one per file")
      ->delimiter(',');
  cmd->add_option("--title", args->options.title, "Plot title");
  cmd->add_option("--xlabel", args->options.xlabel, "x-axis label (default: t [s])");
  cmd->add_option("--ylabel", args->options.ylabel,
                  "y-axis label (default: from the column names and units)");
  cmd->add_option("--xrange", args->options.xrange, "x-axis limits MIN:MAX (either may be left out: 0.5:)");
  cmd->add_option("--yrange", args->options.yrange, "y-axis limits MIN:MAX (either may be left out: :250)");
  cmd->add_option("--width", args->options.width, "Width in pixels")
      ->default_val(900)
      ->check(CLI::Range(100, 10000));
  cmd->add_option("--height", args->options.height, "Height in pixels")
      ->default_val(540)
      ->check(CLI::Range(100, 10000));
  cmd->add_option("--script", args->script_out, "Also write the gnuplot script to this file");
  cmd->callback([args, &status] { status = run_plot(*args); });
}

}  // namespace blocksim::cli
