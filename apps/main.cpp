// blocksim: the command-line program. Thin: parses arguments and calls the libraries.
#include <cstdlib>
#include <iostream>
#include <string>

#include "apps/commands.hpp"
#include "tuning/mpi/launch.hpp"

namespace {

// Under mpirun/srun with several ranks only tune and sweep share the work; any other command would run once
// per rank, each writing the same files. Rank 0 says so (the others quietly), and every rank exits 2.
bool refuse_other_commands_on_ranks(int argc, char** argv) {
  if (blocksim::mpi::launched_size() <= 1) return false;
  std::string command;
  for (int i = 1; i < argc && command.empty(); ++i)
    if (argv[i][0] != '-') command = argv[i];
  if (command.empty() || command == "tune" || command == "sweep") return false;
  const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
  if (!rank) rank = std::getenv("PMI_RANK");
  if (!rank) rank = std::getenv("PMIX_RANK");
  if (!rank || std::string(rank) == "0")
    std::cerr << "error: only `blocksim tune` and `blocksim sweep` run on several MPI ranks; run `blocksim "
              << command << "` without mpirun/srun\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (refuse_other_commands_on_ranks(argc, argv)) return 2;
  blocksim::mpi::hand_over_if_launched(argv);  // under mpirun/srun: the blocksim with MPI, if this is not it
  CLI::App app{"blocksim — block-diagram simulator (YAML diagrams, PUMA 560 robot blocks, PSO tuning)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "blocksim 0.1.0");
  int status = 0;
  using namespace blocksim::apps;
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
  add_convert_command(app, status);
  add_linearize_command(app, status);
  add_bode_command(app, status);
  add_margins_command(app, status);
  add_step_command(app, status);
  add_trim_command(app, status);
  add_inspect_command(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // a command-line mistake is bad input: exit 2, like every input error
  }
  return status;
}
