#pragma once
// Each subcommand of the blocksim program lives in its own apps/cmd_*.cpp and registers itself here.
// A command's callback stores its exit status in `status` (0 success, 1 run failure, 2 bad input).
#include <CLI/CLI.hpp>

namespace blocksim::apps {

void add_run_command(CLI::App& app, int& status);
void add_validate_command(CLI::App& app, int& status);
void add_graph_command(CLI::App& app, int& status);
void add_blocks_command(CLI::App& app, int& status);
void add_robot_command(CLI::App& app, int& status);
void add_metrics_command(CLI::App& app, int& status);
void add_plot_command(CLI::App& app, int& status);
void add_tune_command(CLI::App& app, int& status);
void add_sweep_command(CLI::App& app, int& status);
void add_study_command(CLI::App& app, int& status);
void add_convert_command(CLI::App& app, int& status);
void add_linearize_command(CLI::App& app, int& status);
void add_bode_command(CLI::App& app, int& status);
void add_margins_command(CLI::App& app, int& status);
void add_step_command(CLI::App& app, int& status);
void add_trim_command(CLI::App& app, int& status);
void add_inspect_command(CLI::App& app, int& status);

}  // namespace blocksim::apps
