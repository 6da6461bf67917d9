// blocksim: the command-line program. Thin: parses arguments and calls the libraries.
#include <iostream>

#include "apps/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"blocksim — block-diagram simulator (YAML diagrams, PUMA 560 robot blocks, PSO tuning)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "blocksim 0.1.0");
  int status = 0;
  using namespace blocksim::cli;
  add_run_command(app, status);
  add_validate_command(app, status);
  add_graph_command(app, status);
  add_blocks_command(app, status);
  add_robot_command(app, status);
  add_metrics_command(app, status);
  add_plot_command(app, status);
  add_tune_command(app, status);
  add_sweep_command(app, status);
  add_study_command(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // a command-line mistake is bad input: exit 2, like every input error
  }
  return status;
}
