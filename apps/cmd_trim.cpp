// blocksim trim DIAGRAM [--fix block.port=VALUE]… [--free NAME]… [--at T] [-o FILE]: an operating point
// where the states stand still (design/trim.hpp), as the file `linearize --op` reads.
#include <fstream>
#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "design/trim.hpp"

namespace blocksim::apps {

void add_trim_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("trim", "Operating point where the derivatives vanish (Newton's method)");
  auto a = std::make_shared<DiagramArgs>();
  auto o = std::make_shared<design::TrimOptions>();
  auto output = std::make_shared<std::string>();
  cmd->add_option("diagram", a->path, "Diagram file (YAML)")->required();
  cmd->add_option("--fix", o->fix, "Hold an output: block.port=VALUE or block.port=V1,V2,… (repeatable)");
  cmd->add_option("--free", o->free,
                  "Free a state (block.x[i], block.z[i], or a block: all its states; default: every state) or a "
                  "signal block.port[i] whose value is found too (repeatable)");
  cmd->add_option("--at", o->at, "Start from the state of a simulation at T (default: the initial state)");
  cmd->add_option("--tol", o->tol, "Largest residual, relative to 1 + |value| (default 1e-10)");
  cmd->add_option("--max-iterations", o->max_iterations, "Newton iterations (default 50)");
  cmd->add_option("--step", o->step, "Relative step of central differences (default 1e-6)");
  cmd->add_option("-o,--output", *output, "Write the operating point to FILE (default: stdout)");
  cmd->add_option("--set", a->sets, "Override a parameter: NAME=VALUE or BLOCK.PARAM=VALUE");
  cmd->callback([=, &status] {
    status = guarded([&] {
      auto d = Diagram::load(a->path, overrides_of(*a));
      const design::TrimResult r = design::trim(d, *o);
      const std::string text = design::to_yaml(r.op);
      if (output->empty()) {
        std::cout << text;
      } else {
        std::ofstream f(*output);
        f << text;
        if (!f) throw std::runtime_error("cannot write '" + *output + "'");
      }
      std::cerr << "trimmed in " << r.iterations << " Newton iterations (" << (r.method.empty() ? "none needed" : r.method)
                << "), largest residual " << r.residual << "\n";
      return 0;
    });
  });
}

}  // namespace blocksim::apps
