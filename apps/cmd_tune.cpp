// blocksim tune SPEC [--out DIR] [--seed N] [--threads N] [--resume] [--iterations N] [--particles N]
//                    [--variant inertia|constriction|random]
// PSO over a diagram's parameters (tuning/). SIGINT/SIGTERM stop after the current iteration, with a
// checkpoint that --resume continues exactly; a second signal ends the program at once. Under mpirun/srun
// rank 0 tunes and the other ranks evaluate points for it (tuning/mpi/).
#include <unistd.h>

#include <csignal>
#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "tuning/cluster.hpp"
#include "tuning/mpi/launch.hpp"
#include "tuning/pso/checkpoint.hpp"
#include "tuning/tuner.hpp"

namespace blocksim::apps {

void add_tune_command(CLI::App& app, int& status) {
  auto* cmd =
      app.add_subcommand("tune", "Tune diagram parameters with particle-swarm optimisation (a tune spec)");
  auto args = std::make_shared<tuning::TuneArgs>();
  auto no_plot = std::make_shared<bool>(false);
  cmd->add_option("spec", args->spec, "Tune spec (YAML): diagram, tunables, objective, pso")->required();
  cmd->add_option("--out", args->out, "Output directory (default out/tune/<spec name>/)");
  cmd->add_option("--seed", args->seed, "Random seed (overrides pso.seed)");
  add_threads_option(*cmd, args->threads);
  cmd->add_option("--iterations", args->iterations, "Iterations (overrides pso.iterations)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--particles", args->particles, "Particles (overrides pso.particles)")
      ->check(CLI::PositiveNumber);
  auto variant = std::make_shared<std::string>();
  cmd->add_option(
         "--variant", *variant,
         "PSO variant (overrides pso.variant; another variant than the spec's brings its own w, c1, c2)")
      ->check(CLI::IsMember({"inertia", "constriction", "random"}));
  cmd->add_flag("--resume", args->resume, "Continue from the checkpoint in the output directory");
  cmd->add_flag("--no-plot", *no_plot, "Do not draw convergence.png");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress and no summary");
  cmd->callback([args, no_plot, variant, &status] {
    status = guarded([&] {
      tuning::TuneArgs a = *args;
      if (!variant->empty()) a.variant = pso::parse_variant(*variant);
      a.plot = !*no_plot;
      a.terminal = ::isatty(STDERR_FILENO) == 1;
      const StopSignals signals;
      a.stop = &signals.flag();
      // Started by mpirun/srun: every rank runs this command; rank 0 tunes, the others evaluate for it.
      const std::unique_ptr<tuning::Cluster> cluster = mpi::join_if_launched();
      if (cluster && a.threads == 0) a.threads = cluster->default_threads();
      if (cluster && !cluster->root()) {
        tuning::serve_tune(a, *cluster);
        return 0;
      }
      a.cluster = cluster.get();
      tuning::TuneOutcome oc;
      try {
        oc = tuning::run_tune(a, std::cout, std::cerr);
      } catch (const pso::CheckpointError& e) {
        std::cerr << "error: cannot resume: " << e.what() << "\n"
                  << "note: the checkpoint is left as it is; run without --resume to start over\n";
        return 2;
      } catch (const tuning::ClusterError& e) {
        if (!e.reported()) std::cerr << "error: " << e.what() << "\n";
        return 1;
      }
      if (oc.interrupted) return 128 + (signals.signal() ? signals.signal() : SIGINT);
      if (oc.result.evaluations > 0 && oc.result.failures == oc.result.evaluations) return 1;
      return 0;
    });
  });
}

}  // namespace blocksim::apps
