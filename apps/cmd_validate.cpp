// blocksim validate DIAGRAM: load, flatten, compile and check the solver settings, without running.
#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "scheduler/simulator.hpp"
#include "scheduler/solver.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

namespace {

// The settings the run will use, each marked where it is the default rather than the file's, so that no
// default acts unseen (rk4 without dt steps 1 ms).
std::string solver_settings(const SolverSpec& s, bool fixed_step) {
  std::string out = "solver " + s.method + ":";
  bool first = true;
  const auto item = [&](const std::string& key, const std::string& value, const std::string& unset) {
    out += std::string(first ? " " : ", ") + key + " " + value;
    if (s.locs.count(key) == 0) out += " (" + unset + ")";
    first = false;
  };
  const auto num = [](double v) { return format_number(v); };
  item("t_end", num(s.t_end), "default");
  const double log_dt = s.log_dt > 0 ? s.log_dt : s.dt;
  if (fixed_step) {
    item("dt", num(s.dt), "default");
    item("log_dt", num(log_dt), "= dt");
  } else {
    item("log_dt", num(log_dt), s.locs.count("dt") ? "= dt" : "= the default dt");
    item("rtol", num(s.rtol), "default");
    item("atol", num(s.atol), "default");
    item("max_step", s.max_step > 0 ? num(s.max_step) : "none", "default");
    const bool cvode = s.method == "bdf" || s.method == "adams";
    item("initial_step",
         s.initial_step > 0 ? num(s.initial_step)
         : cvode            ? "estimated"
                            : num(s.dt),
         cvode ? "default" : "= dt");
    if (cvode) item("jacobian", s.jacobian, "default");
    if (cvode)
      item("max_order",
           s.max_order > 0     ? std::to_string(s.max_order)
           : s.method == "bdf" ? "5"
                               : "12",
           "default");
    item("event_tol", num(s.event_tol), "default");
  }
  item("zeno_events", std::to_string(s.zeno_events), "default");
  item("zeno_span", num(s.zeno_span), "default");
  item("max_magnitude", num(s.max_magnitude), "default");
  return out;
}

}  // namespace

void add_validate_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("validate", "Check a diagram without running it");
  auto args = std::make_shared<DiagramArgs>();
  cmd->add_option("diagram", args->path, "Diagram file (YAML)")->required();
  cmd->add_option("--set", args->sets, "Override a parameter: NAME=VALUE or BLOCK.PARAM=VALUE");
  cmd->add_option("--params", args->params_file, "YAML file of overrides");
  cmd->callback([=, &status] {
    status = guarded([&] {
      auto d = Diagram::load(args->path, overrides_of(*args));
      check_solver(*d, d->solver());
      for (const auto& w : d->warnings()) std::cerr << w << "\n";
      int signals = 0;
      for (int b = 0; b < d->num_blocks(); ++b)
        for (int w : d->output_widths(b)) signals += w;
      std::cout << args->path << ": ok: " << d->num_blocks() << " blocks, " << signals
                << " signal elements, solver " << d->solver().method << "\n";
      std::cout << solver_settings(d->solver(), find_solver(d->solver().method)->fixed_step) << "\n";
      return 0;
    });
  });
}

}  // namespace blocksim::apps
