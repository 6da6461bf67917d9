// blocksim bode DIAGRAM (--in P… --out P… | --loop P) [--w-min W --w-max W --points N] [--csv FILE] [-o FILE.png]:
// magnitude (dB) and phase (deg) of the linear model between signals (design/frequency.hpp), one curve per
// input and output element pair, as CSV and as a picture through gnuplot.
#include <cmath>
#include <sstream>

#include "analysis/plot_script.hpp"
#include "apps/commands.hpp"
#include "apps/design_args.hpp"
#include "design/frequency.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

void add_bode_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("bode", "Bode magnitude and phase between two signals of a diagram");
  auto a = std::make_shared<LinearizeArgs>();
  auto w_min = std::make_shared<double>(0), w_max = std::make_shared<double>(0);
  auto points = std::make_shared<int>(400);
  auto out = std::make_shared<ResponseOutput>();
  add_linearize_options(*cmd, *a, true);
  cmd->add_option("--w-min", *w_min, "Lowest frequency, rad/s (default: 1e-3 of the slowest pole or zero)");
  cmd->add_option("--w-max", *w_max, "Highest frequency, rad/s (default: 1e3 of the fastest; sampled: pi/T)");
  cmd->add_option("--points", *points, "Log-spaced frequencies (default 400)")->check(CLI::Range(2, 1000000));
  add_response_output_options(*cmd, *out, "w_rad_s, magnitude_db, phase_deg");
  cmd->callback([=, &status] {
    status = guarded([&] {
      double sign = 1;
      const design::LinearModel m = linear_model(*a, sign);
      double lo = *w_min, hi = *w_max;
      frequency_range(m, lo, hi);
      // One curve per input and output pair; a single pair keeps the plain three columns.
      const bool siso = m.inputs.size() == 1 && m.outputs.size() == 1;
      std::vector<design::BodeData> curves;
      std::vector<std::string> labels;
      for (size_t o = 0; o < m.outputs.size(); ++o)
        for (size_t i = 0; i < m.inputs.size(); ++i) {
          curves.push_back(design::bode(m, lo, hi, *points, static_cast<int>(o), static_cast<int>(i)));
          labels.push_back(sign < 0 ? "L at " + m.inputs[i] : m.outputs[o] + " / " + m.inputs[i]);
        }
      if (curves.empty()) throw InputError({"<command line>", 0, 0}, "bode: the points give no input or no output");
      std::ostringstream text;
      text.precision(17);
      text << "w_rad_s";
      for (const auto& l : labels) text << (siso ? std::string(",magnitude_db,phase_deg") : "," + l + " magnitude_db," + l + " phase_deg");
      text << "\n";
      for (size_t k = 0; k < curves[0].w.size(); ++k) {
        text << curves[0].w[k];
        for (const auto& b : curves) text << "," << b.magnitude_db[k] << "," << b.phase_deg[k];
        text << "\n";
      }
      const std::string csv_path = write_response_csv(*out, text.str());
      if (out->png.empty()) return 0;
      analysis::PlotSpec spec;
      spec.output = out->png;
      spec.format = analysis::image_format_for(out->png);
      spec.title = (siso ? labels[0] : std::string("Bode, each output / input")) +
                   (m.sample_time > 0 ? " (sampled, T = " + format_number(m.sample_time) + " s)" : "");
      spec.height = analysis::picture_height(2);
      analysis::PlotPanel mag;
      mag.ylabel = "magnitude [dB]", mag.show_key = !siso;
      mag.log_x = true;
      analysis::PlotPanel ph;
      ph.xlabel = "w [rad/s]", ph.ylabel = "phase [deg]", ph.show_key = false;
      ph.log_x = true;
      for (size_t c = 0; c < curves.size(); ++c) {
        const int colour = static_cast<int>(c) + 1;
        mag.lines.push_back({.file = csv_path, .x_column = 0, .column = 1 + 2 * c, .title = siso ? "" : labels[c], .colour = colour});
        ph.lines.push_back({.file = csv_path, .x_column = 0, .column = 2 + 2 * c, .colour = colour});
      }
      spec.panels = {mag, ph};
      return draw_response(spec);
    });
  });
}

}  // namespace blocksim::apps
