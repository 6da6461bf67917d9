// blocksim run DIAGRAM [--set NAME=VALUE]… [--params FILE] [--out DIR] [--t-end T] [--solver M] [--dt H]
//              [--stats] [--events FILE] [--no-scopes] [--log-queue-rows N] [--log-format csv|mat|h5]
#include <fstream>
#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "scheduler/context.hpp"
#include "scheduler/log_options.hpp"
#include "scheduler/scope_writer.hpp"
#include "scheduler/simulator.hpp"
#include "scheduler/solver.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

namespace {

// `--stats`: one "name value" line each, the same names for every solver (0 where it has no such count).
void print_stats(const SolverStats& s, const std::string& method) {
  std::cout << "solver " << method << "\n"
            << "steps " << s.steps << "\n"
            << "error_test_failures " << s.rejected << "\n"
            << "evaluations " << s.evaluations << "\n"
            << "jacobians " << s.jacobians << "\n"
            << "dq_evaluations " << s.dq_evaluations << "\n"
            << "nonlinear_iterations " << s.nonlinear_iterations << "\n"
            << "nonlinear_failures " << s.nonlinear_failures << "\n"
            << "zero_crossing_evaluations " << s.zero_crossing_evaluations << "\n"
            << "events " << s.events << "\n"
            << "solve_seconds " << format_number(s.solve_seconds) << "\n"
            << "jacobian " << (s.jacobian.empty() ? "none" : s.jacobian) << "\n";
  if (!s.jacobian_note.empty()) std::cout << "jacobian_note " << s.jacobian_note << "\n";
}

// `--events FILE`: t,block,surface,direction, one row per crossing handled, in the order they were.
void write_events(const std::string& path, const Diagram& d, const RunResult& r) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "t,block,surface,direction\n";
  for (const EventRecord& e : r.events) {
    out << format_number(e.t) << ',' << d.block(e.block).name << ',' << e.surface << ','
        << (e.direction > 0 ? "rising" : "falling") << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + path + " (disk full?)");
}

}  // namespace

void add_run_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("run", "Simulate a diagram and write its scopes (CSV, MAT or HDF5)");
  auto args = std::make_shared<DiagramArgs>();
  auto solver = std::make_shared<SolverArgs>();
  auto out = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto stats = std::make_shared<bool>(false);
  auto events = std::make_shared<std::string>();
  auto no_scopes = std::make_shared<bool>(false);
  auto queue_rows = std::make_shared<size_t>(kDefaultLogQueueRows);
  auto log_format = std::make_shared<std::string>();
  cmd->add_option("diagram", args->path, "Diagram file (YAML)")->required();
  cmd->add_option("--set", args->sets, "Override a parameter: NAME=VALUE or BLOCK.PARAM=VALUE (repeatable)");
  cmd->add_option("--params", args->params_file,
                  "YAML file of NAME: VALUE overrides (e.g. a tuner's best.yaml)");
  cmd->add_option("--out", *out, "Output directory (default out/<diagram name>/)");
  cmd->add_option("--t-end", solver->t_end, "End time [s]");
  cmd->add_option("--solver", solver->method, solver_names());
  cmd->add_option("--dt", solver->dt,
                  "Step size [s] (euler, rk4; dopri5: its first step unless initial_step; bdf, adams: only "
                  "the default log_dt)");
  cmd->add_flag("-q,--quiet", *quiet, "Print nothing on success");
  cmd->add_flag("--stats", *stats,
                "Print the solver's counts (steps, evaluations, Jacobians, Newton iterations, events) and "
                "the solve's wall time");
  cmd->add_option("--log-format", *log_format,
                  "Format of the scopes that name none: csv (default), mat (MAT-file v7.3) or h5 (HDF5)");
  cmd->add_option("--events", *events,
                  "Write every zero-crossing event to FILE (CSV: t,block,surface,direction)");
  cmd->add_flag("--no-scopes", *no_scopes,
                "Record no scope and write no file (the run's cost without logging)");
  cmd->add_option("--log-queue-rows", *queue_rows,
                  "Rows each scope may have queued for the writer thread before the simulation waits (its "
                  "memory: N x (columns) x 8 bytes)")
      ->default_val(kDefaultLogQueueRows)
      ->check(CLI::Range(size_t{2}, size_t{1} << 30));
  cmd->callback([=, &status] {
    status = guarded([&] {
      const std::optional<LogFormat> run_format =
          log_format->empty() ? std::nullopt
                              : std::optional(require_log_format(*log_format, {"<command line>", 0, 0}));
      const ParameterSet set = overrides_of(*args);
      auto diagram = Diagram::load(args->path, set);
      for (const auto& w : diagram->warnings()) std::cerr << w << "\n";
      const SolverSpec spec = solver_with(*diagram, *solver);
      Context ctx(diagram);
      if (run_format) use_log_format(ctx, *run_format);
      const std::string dir = output_dir(*out, diagram->name());
      RunOptions options;
      options.stream_dir = dir;  // scopes stream to DIR/FILE.partial as the run goes, on a thread of their own
      options.record = !*no_scopes;
      options.log_queue_rows = *queue_rows;
      options.record_events = !events->empty();
      const RunResult r = simulate(ctx, spec, options);
      const auto written = *no_scopes ? std::vector<WrittenScope>{} : write_scopes(ctx, dir, r.ok);
      if (!events->empty()) write_events(*events, *diagram, r);  // also for a failed run: what led there
      if (*stats) print_stats(r.stats, spec.method);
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
        if (*no_scopes) {
          std::cout << "(--no-scopes: nothing written)\n";
        } else if (written.empty()) {
          std::cout << "(the diagram has no scope; nothing written)\n";
        }
      }
      return 0;
    });
  });
}

}  // namespace blocksim::apps
