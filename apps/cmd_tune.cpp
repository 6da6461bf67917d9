// blocksim tune SPEC [--out DIR] [--seed N] [--threads N] [--resume] [--iterations N] [--particles N]
//                    [--variant inertia|constriction|random]
// PSO over a diagram's parameters (tuning/). SIGINT/SIGTERM stop after the current iteration, with a
// checkpoint that --resume continues exactly; a second signal ends the program at once.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "tuning/pso/checkpoint.hpp"
#include "tuning/tuner.hpp"

namespace blocksim::cli {

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  g_stop.store(true);
}

// Installs the handlers for the lifetime of the tuning; SA_RESETHAND makes a second signal fatal.
class StopSignals {
 public:
  StopSignals() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace

void add_tune_command(CLI::App& app, int& status) {
  auto* cmd =
      app.add_subcommand("tune", "Tune diagram parameters with particle-swarm optimisation (a tune spec)");
  auto args = std::make_shared<tune::TuneArgs>();
  auto no_plot = std::make_shared<bool>(false);
  cmd->add_option("spec", args->spec, "Tune spec (YAML): diagram, tunables, objective, pso")->required();
  cmd->add_option("--out", args->out, "Output directory (default out/tune/<spec name>/)");
  cmd->add_option("--seed", args->seed, "Random seed (overrides pso.seed)");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(0u, 1024u));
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
      tune::TuneArgs a = *args;
      if (!variant->empty()) a.variant = pso::parse_variant(*variant);
      a.plot = !*no_plot;
      a.terminal = ::isatty(STDERR_FILENO) == 1;
      g_stop.store(false);
      g_signal = 0;
      a.stop = &g_stop;
      const StopSignals signals;
      tune::TuneOutcome oc;
      try {
        oc = tune::run_tune(a, std::cout, std::cerr);
      } catch (const pso::CheckpointError& e) {
        std::cerr << "error: cannot resume: " << e.what() << "\n"
                  << "note: the checkpoint is left as it is; run without --resume to start over\n";
        return 2;
      }
      if (oc.interrupted) return 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT);
      if (oc.result.evaluations > 0 && oc.result.failures == oc.result.evaluations) return 1;
      return 0;
    });
  });
}

}  // namespace blocksim::cli
