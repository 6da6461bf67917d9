// blocksim linearize DIAGRAM --in P… --out P… [--open P…] [--at T | --op FILE] [--format yaml|numpy|matlab]
// [-o FILE]: the state-space model between the points (design/linearize.hpp).
#include <fstream>
#include <iostream>

#include "apps/commands.hpp"
#include "apps/design_args.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

void add_linearize_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("linearize", "State-space model (A, B, C, D) of a diagram between named signals");
  auto a = std::make_shared<LinearizeArgs>();
  auto format = std::make_shared<std::string>("yaml");
  auto output = std::make_shared<std::string>();
  add_linearize_options(*cmd, *a, false);
  cmd->add_option("--format", *format, "yaml (default), numpy or matlab")->check(CLI::IsMember({"yaml", "numpy", "matlab"}));
  cmd->add_option("-o,--output", *output, "Write to FILE instead of stdout");
  cmd->callback([=, &status] {
    status = guarded([&] {
      double sign = 1;
      const design::LinearModel m = linear_model(*a, sign);
      const std::string text = *format == "numpy" ? design::to_numpy(m) : *format == "matlab" ? design::to_matlab(m) : design::to_yaml(m);
      if (output->empty()) {
        std::cout << text << std::flush;  // before the note on stderr, so that the two come in order
      } else {
        std::ofstream f(*output);
        f << text;
        if (!f) throw std::runtime_error("cannot write '" + *output + "'");
      }
      std::cerr << "linearised at t=" << m.t << " by " << m.method << " (" << m.method_note << "), " << m.evaluations
                << " diagram evaluations; "
                << (m.sample_time > 0 ? "sampled, T = " + format_number(m.sample_time) + " s" : std::string("continuous")) << "\n";
      return 0;
    });
  });
}

}  // namespace blocksim::apps
