#include "apps/response_command.hpp"

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "analysis/gnuplot.hpp"

namespace blocksim::apps {

namespace {

struct ResponseOutput {
  std::string csv;  // --csv FILE ("" : beside the picture, or stdout without one)
  std::string png;  // -o FILE.png|svg
};

// The columns as CSV text: the header, then one row per value, 17 significant digits (a double read back).
std::string csv_text(const Response& r) {
  std::ostringstream text;
  text.precision(17);
  for (size_t c = 0; c < r.names.size(); ++c) text << (c ? "," : "") << r.names[c];
  text << "\n";
  const size_t rows = r.columns.empty() ? 0 : r.columns[0].size();
  for (size_t k = 0; k < rows; ++k) {
    for (size_t c = 0; c < r.columns.size(); ++c) text << (c ? "," : "") << r.columns[c][k];
    text << "\n";
  }
  return text.str();
}

// Writes `text` where `out` says; the path written ("" for stdout), which the picture's lines read.
std::string write_csv(const ResponseOutput& out, const std::string& text) {
  std::string path = out.csv;
  if (path.empty() && !out.png.empty()) path = out.png.substr(0, out.png.rfind('.')) + ".csv";
  if (path.empty()) {
    std::cout << text;
    return path;
  }
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  return path;
}

// Draws `spec` through gnuplot: 0, or 1 with gnuplot's messages on stderr.
int draw(const analysis::PlotSpec& spec) {
  const analysis::GnuplotRun r = analysis::run_gnuplot(analysis::gnuplot_script(spec));
  if (r.status == analysis::GnuplotRun::Status::Ok) return 0;
  std::cerr << "error: gnuplot could not draw " << spec.output << ": " << r.messages << "\n";
  return 1;
}

}  // namespace

void add_response_command(CLI::App& app, int& status, ResponseCommand command) {
  auto* cmd = app.add_subcommand(command.name, command.description);
  auto a = std::make_shared<LinearizeArgs>();
  auto out = std::make_shared<ResponseOutput>();
  add_linearize_options(*cmd, *a, command.loop);
  if (command.add_options) command.add_options(*cmd);
  cmd->add_option("--csv", out->csv, "CSV of " + command.columns + " (default: stdout, or FILE.csv beside -o)");
  cmd->add_option("-o,--output", out->png, "Picture FILE.png or FILE.svg through gnuplot");
  cmd->callback([a, out, respond = std::move(command.respond), &status] {
    status = guarded([&] {
      const Response r = respond(*a);
      const std::string csv_path = write_csv(*out, csv_text(r));
      if (out->png.empty()) return 0;
      analysis::PlotSpec spec = r.picture();
      spec.output = out->png;
      spec.format = analysis::image_format_for(out->png);
      for (auto& p : spec.panels)
        for (auto& l : p.lines) {
          if (!l.constant) l.file = csv_path;
          analysis::widen_y_extent(p, l, r.columns.at(l.x_column), r.columns.at(l.column));
        }
      return draw(spec);
    });
  });
}

}  // namespace blocksim::apps
