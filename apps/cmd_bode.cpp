// blocksim bode DIAGRAM (--in P --out P | --loop P) [--w-min W --w-max W --points N] [--csv FILE] [-o FILE.png]:
// magnitude (dB) and phase (deg) of the linear model between two signals (design/frequency.hpp), as CSV
// and as a picture through gnuplot.
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "analysis/gnuplot.hpp"
#include "analysis/plot_script.hpp"
#include "apps/commands.hpp"
#include "apps/design_args.hpp"
#include "design/frequency.hpp"
#include "util/input_error.hpp"

namespace blocksim::apps {

void add_bode_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("bode", "Bode magnitude and phase between two signals of a diagram");
  auto a = std::make_shared<LinearizeArgs>();
  auto w_min = std::make_shared<double>(0), w_max = std::make_shared<double>(0);
  auto points = std::make_shared<int>(400);
  auto csv = std::make_shared<std::string>(), png = std::make_shared<std::string>();
  add_linearize_options(*cmd, *a, true);
  cmd->add_option("--w-min", *w_min, "Lowest frequency, rad/s (default: 1e-3 of the slowest pole or zero)");
  cmd->add_option("--w-max", *w_max, "Highest frequency, rad/s (default: 1e3 of the fastest; sampled: pi/T)");
  cmd->add_option("--points", *points, "Log-spaced frequencies (default 400)")->check(CLI::Range(2, 1000000));
  cmd->add_option("--csv", *csv, "CSV of w_rad_s, magnitude_db, phase_deg (default: stdout, or FILE.csv beside -o)");
  cmd->add_option("-o,--output", *png, "Picture FILE.png or FILE.svg through gnuplot");
  cmd->callback([=, &status] {
    status = guarded([&] {
      double sign = 1;
      const design::LinearModel m = linear_model(*a, sign);
      check_siso(m, "bode");
      double lo = *w_min, hi = *w_max;
      frequency_range(m, lo, hi);
      const design::BodeData b = design::bode(m, lo, hi, *points);
      std::ostringstream text;
      text.precision(17);
      text << "w_rad_s,magnitude_db,phase_deg\n";
      for (size_t k = 0; k < b.w.size(); ++k) text << b.w[k] << "," << b.magnitude_db[k] << "," << b.phase_deg[k] << "\n";
      std::string csv_path = *csv;
      if (csv_path.empty() && !png->empty()) csv_path = png->substr(0, png->rfind('.')) + ".csv";
      if (csv_path.empty()) {
        std::cout << text.str();
      } else {
        std::ofstream f(csv_path);
        f << text.str();
        if (!f) throw std::runtime_error("cannot write '" + csv_path + "'");
      }
      if (png->empty()) return 0;
      analysis::PlotSpec spec;
      spec.output = *png;
      spec.format = analysis::image_format_for(*png);
      spec.title = (sign < 0 ? "loop transfer at " + m.inputs[0] : m.outputs[0] + " / " + m.inputs[0]) +
                   (m.sample_time > 0 ? " (sampled, T = " + std::to_string(m.sample_time) + " s)" : "");
      spec.height = analysis::picture_height(2);
      analysis::PlotPanel mag;
      mag.ylabel = "magnitude [dB]", mag.show_key = false;
      mag.log_x = true;
      mag.lines.push_back({.file = csv_path, .x_column = 0, .column = 1, .colour = 1});
      analysis::PlotPanel ph;
      ph.xlabel = "w [rad/s]", ph.ylabel = "phase [deg]", ph.show_key = false;
      ph.log_x = true;
      ph.lines.push_back({.file = csv_path, .x_column = 0, .column = 2, .colour = 1});
      spec.panels = {mag, ph};
      const analysis::GnuplotRun r = analysis::run_gnuplot(analysis::gnuplot_script(spec));
      if (r.status != analysis::GnuplotRun::Status::Ok) {
        std::cerr << "error: gnuplot could not draw " << *png << ": " << r.messages << "\n";
        return 1;
      }
      return 0;
    });
  });
}

}  // namespace blocksim::apps
