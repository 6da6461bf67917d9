// blocksim sweep SPEC [--params FILE] [--set NAME=VALUE]… [--out DIR] [--threads N]
// The tune spec's objective over a grid or a Monte-Carlo sample of parameters (tuning/sweep.hpp); under
// mpirun/srun the rows are shared out over the ranks (tuning/mpi/).
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <optional>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "tuning/cluster.hpp"
#include "tuning/mpi/launch.hpp"
#include "tuning/sweep.hpp"

namespace blocksim::apps {

void add_sweep_command(CLI::App& app, int& status) {
  auto* cmd =
      app.add_subcommand("sweep", "Run a tune spec's objective over a grid or a random sample of parameters");
  auto args = std::make_shared<tuning::SweepArgs>();
  cmd->add_option("spec", args->spec, "Spec (YAML) with a sweep section: grid or samples/seed/ranges")
      ->required();
  cmd->add_option("--params", args->params_file, "YAML file of fixed NAME: VALUE (e.g. a tuner's best.yaml)");
  cmd->add_option("--set", args->sets, "Fix a parameter: NAME=VALUE or BLOCK.PARAM=VALUE (repeatable)");
  cmd->add_option("--out", args->out, "Output directory (default out/sweep/<spec name>/)");
  add_threads_option(*cmd, args->threads);
  cmd->add_flag("-q,--quiet", args->quiet, "No progress and no summary");
  cmd->callback([args, &status] {
    status = guarded([&] {
      tuning::SweepArgs a = *args;
      a.terminal = ::isatty(STDERR_FILENO) == 1;
      // Started by mpirun/srun: rank 0 sweeps and writes, the other ranks evaluate rows for it. Only then
      // are signals caught, to tell a lost rank (mpirun signals the job) from a stop.
      const std::unique_ptr<tuning::Cluster> cluster = mpi::join_if_launched();
      std::optional<StopSignals> signals;
      if (cluster) {
        signals.emplace();
        a.stop = &signals->flag();
        if (a.threads == 0) a.threads = cluster->default_threads();
        if (!cluster->root()) {
          tuning::serve_sweep(a, *cluster);
          return 0;
        }
        a.cluster = cluster.get();
      }
      tuning::SweepOutcome oc;
      try {
        oc = tuning::run_sweep(a, std::cout, std::cerr);
      } catch (const tuning::ClusterError& e) {
        if (!e.reported()) std::cerr << "error: " << e.what() << "\n";
        return 1;
      }
      if (oc.interrupted) return 128 + (signals && signals->signal() ? signals->signal() : SIGINT);
      return oc.runs > 0 && oc.failed == oc.runs ? 1 : 0;
    });
  });
}

}  // namespace blocksim::apps
