// blocksim sweep SPEC [--params FILE] [--set NAME=VALUE]… [--out DIR] [--threads N]
// The tune spec's objective over a grid or a Monte-Carlo sample of parameters (tuning/sweep.hpp).
#include <unistd.h>

#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "tuning/sweep.hpp"

namespace blocksim::cli {

void add_sweep_command(CLI::App& app, int& status) {
  auto* cmd =
      app.add_subcommand("sweep", "Run a tune spec's objective over a grid or a random sample of parameters");
  auto args = std::make_shared<tune::SweepArgs>();
  cmd->add_option("spec", args->spec, "Spec (YAML) with a sweep section: grid or samples/seed/ranges")
      ->required();
  cmd->add_option("--params", args->params_file, "YAML file of fixed NAME: VALUE (e.g. a tuner's best.yaml)");
  cmd->add_option("--set", args->sets, "Fix a parameter: NAME=VALUE or BLOCK.PARAM=VALUE (repeatable)");
  cmd->add_option("--out", args->out, "Output directory (default out/sweep/<spec name>/)");
  cmd->add_option("--threads", args->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(0u, 1024u));
  cmd->add_flag("-q,--quiet", args->quiet, "No progress and no summary");
  cmd->callback([args, &status] {
    status = guarded([&] {
      tune::SweepArgs a = *args;
      a.terminal = ::isatty(STDERR_FILENO) == 1;
      const tune::SweepOutcome oc = tune::run_sweep(a, std::cout, std::cerr);
      return oc.runs > 0 && oc.failed == oc.runs ? 1 : 0;
    });
  });
}

}  // namespace blocksim::cli
