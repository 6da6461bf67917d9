#pragma once
// bode and step: a subcommand that takes a diagram, its points and its operating point (design_args.hpp),
// computes a response of it, and writes that as CSV (--csv FILE, else beside -o, else stdout) and, with -o, as
// a picture through gnuplot. The commands say only what their response is and how it is drawn.
#include <functional>
#include <string>
#include <vector>

#include "analysis/plot_script.hpp"
#include "apps/cli_common.hpp"
#include "apps/design_args.hpp"

namespace blocksim::apps {

// A response: its CSV's columns (a header name and the values, every column of one length), and its picture.
struct Response {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  // The picture, built only when -o asks for one: its lines name their CSV column (x_column, column) and
  // leave `file`, output and format to the command, which fills in the CSV written and -o.
  std::function<analysis::PlotSpec()> picture;
};

struct ResponseCommand {
  std::string name, description;
  bool loop = false;    // offers --loop P (L = -T)
  std::string columns;  // what the CSV holds, for --csv's help
  // The command's own options, added after the diagram's and the points' and before --csv and -o (the help
  // lists them in that order).
  std::function<void(CLI::App&)> add_options;
  // The response at the options given; InputErrors are reported as every command's are (guarded).
  std::function<Response(const LinearizeArgs&)> respond;
};

void add_response_command(CLI::App& app, int& status, ResponseCommand command);

}  // namespace blocksim::apps
