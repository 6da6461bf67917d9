// blocksim run DIAGRAM [--set NAME=VALUE]… [--params FILE] [--out DIR] [--t-end T] [--solver M] [--dt H]
#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "scheduler/context.hpp"
#include "scheduler/scope_writer.hpp"
#include "scheduler/simulator.hpp"
#include "util/number_format.hpp"

namespace blocksim::cli {

void add_run_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("run", "Simulate a diagram and write its scopes as CSV");
  auto args = std::make_shared<DiagramArgs>();
  auto solver = std::make_shared<SolverArgs>();
  auto out = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("diagram", args->path, "Diagram file (YAML)")->required();
  cmd->add_option("--set", args->sets, "Override a parameter: NAME=VALUE or BLOCK.PARAM=VALUE (repeatable)");
  cmd->add_option("--params", args->params_file,
                  "YAML file of NAME: VALUE overrides (e.g. a tuner's best.yaml)");
  cmd->add_option("--out", *out, "Output directory (default out/<diagram name>/)");
  cmd->add_option("--t-end", solver->t_end, "End time [s]");
  cmd->add_option("--solver", solver->method, "euler, rk4 or dopri5");
  cmd->add_option("--dt", solver->dt, "Step size [s] (fixed-step solvers; dopri5: first step)");
  cmd->add_flag("-q,--quiet", *quiet, "Print nothing on success");
  cmd->callback([=, &status] {
    status = guarded([&] {
      const ParameterSet set = overrides_of(*args);
      auto diagram = Diagram::load(args->path, set);
      for (const auto& w : diagram->warnings()) std::cerr << w << "\n";
      const SolverSpec spec = solver_with(*diagram, *solver);
      Context ctx(diagram);
      const std::string dir = output_dir(*out, diagram->name());
      RunOptions options;
      options.stream_dir = dir;  // scopes stream to DIR/FILE.partial as the run goes
      const RunResult r = simulate(ctx, spec, options);
      const auto written = write_scopes(ctx, dir, r.ok);
      if (!r.ok) {
        std::cerr << "error: " << r.message << "\n";
        for (const auto& w : written)
          std::cerr << "note: kept " << w.path << " (" << w.rows << " complete rows)\n";
        return 1;
      }
      if (!*quiet) {
        for (const auto& w : written) {
          std::cout << w.path << ": " << w.rows << " rows";
          for (size_t i = 0; i < w.last.size(); ++i)
            std::cout << (i ? ", " : "; final ") << w.labels[i] << "=" << format_number(w.last[i]);
          std::cout << "\n";
        }
        if (written.empty()) std::cout << "(the diagram has no scope; nothing written)\n";
      }
      return 0;
    });
  });
}

}  // namespace blocksim::cli
