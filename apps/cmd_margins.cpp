// blocksim margins DIAGRAM (--loop P | --in P --out P [--open P]) [--w-min --w-max] [--poles]: gain and
// phase margins, their crossover frequencies and the delay margin of a loop (design/frequency.hpp), as YAML.
#include <cmath>
#include <iostream>
#include <sstream>

#include "apps/commands.hpp"
#include "apps/design_args.hpp"
#include "design/frequency.hpp"

namespace blocksim::apps {

namespace {

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return ".nan";
  std::ostringstream s;
  s.precision(17);
  s << (v == 0 ? 0.0 : v);  // no -0
  return s.str();
}

std::string roots(const std::vector<std::complex<double>>& r) {
  std::string s;
  for (const auto& z : r) s += "  - [" + num(z.real()) + ", " + num(z.imag()) + "]\n";
  return s.empty() ? " []\n" : "\n" + s;
}

}  // namespace

void add_margins_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("margins", "Gain, phase and delay margins of a loop of a diagram");
  auto a = std::make_shared<LinearizeArgs>();
  auto w_min = std::make_shared<double>(0), w_max = std::make_shared<double>(0);
  auto with_poles = std::make_shared<bool>(false);
  add_linearize_options(*cmd, *a, true);
  cmd->add_option("--w-min", *w_min, "Lowest frequency searched, rad/s");
  cmd->add_option("--w-max", *w_max, "Highest frequency searched, rad/s");
  cmd->add_flag("--poles", *with_poles, "Also the poles and zeros of the model ([re, im])");
  cmd->callback([=, &status] {
    status = guarded([&] {
      double sign = 1;
      const design::LinearModel m = linear_model(*a, sign);
      check_siso(m, "margins");
      double lo = *w_min, hi = *w_max;
      frequency_range(m, lo, hi);
      const design::Margins g = design::margins(m, lo, hi);
      std::cout << "# margins of L = " << (sign < 0 ? "-" : "") << m.outputs[0] << " / " << m.inputs[0]
                << ", closed as L / (1 + L); searched over " << num(lo) << " to " << num(hi) << " rad/s\n";
      std::cout << "sample_time: " << num(m.sample_time) << "\n";
      std::cout << "gain_margin: " << num(g.gain_margin) << "\ngain_margin_db: " << num(g.gain_margin_db)
                << "\nphase_crossover_rad_s: " << num(g.phase_crossover) << "\nphase_margin_deg: " << num(g.phase_margin)
                << "\ngain_crossover_rad_s: " << num(g.gain_crossover) << "\ndelay_margin_s: " << num(g.delay_margin)
                << "\nupper_gain_margin_db: " << num(g.upper_gain_margin_db)
                << "\nupper_phase_crossover_rad_s: " << num(g.upper_phase_crossover) << "\n";
      std::cout << "method: " << m.method << "\n";
      if (*with_poles) std::cout << "poles:" << roots(design::poles(m)) << "zeros:" << roots(design::zeros(m));
      return 0;
    });
  });
}

}  // namespace blocksim::apps
