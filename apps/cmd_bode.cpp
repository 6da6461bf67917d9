// blocksim bode DIAGRAM (--in P… --out P… | --loop P) [--w-min W --w-max W --points N] [--csv FILE] [-o FILE.png]:
// magnitude (dB) and phase (deg) of the linear model between signals (design/frequency.hpp), one curve per
// input and output element pair, as CSV and as a picture through gnuplot (response_command.hpp).
#include <memory>

#include "analysis/plot_script.hpp"
#include "apps/commands.hpp"
#include "apps/response_command.hpp"
#include "design/frequency.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

void add_bode_command(CLI::App& app, int& status) {
  auto w_min = std::make_shared<double>(0), w_max = std::make_shared<double>(0);
  auto points = std::make_shared<int>(400);
  ResponseCommand c;
  c.name = "bode", c.description = "Bode magnitude and phase between two signals of a diagram";
  c.loop = true;
  c.columns = "w_rad_s, magnitude_db, phase_deg";
  c.add_options = [=](CLI::App& cmd) {
    cmd.add_option("--w-min", *w_min, "Lowest frequency, rad/s (default: 1e-3 of the slowest pole or zero)");
    cmd.add_option("--w-max", *w_max, "Highest frequency, rad/s (default: 1e3 of the fastest; sampled: pi/T)");
    cmd.add_option("--points", *points, "Log-spaced frequencies (default 400)")->check(CLI::Range(2, 1000000));
  };
  c.respond = [=](const LinearizeArgs& a) {
    double sign = 1;
    const design::LinearModel m = linear_model(a, sign);
    double lo = *w_min, hi = *w_max;
    frequency_range(m, lo, hi);
    // One curve per input and output pair; a single pair keeps the plain three columns.
    const bool siso = m.inputs.size() == 1 && m.outputs.size() == 1;
    Response r;
    std::vector<std::string> labels;
    r.names = {"w_rad_s"};
    for (size_t o = 0; o < m.outputs.size(); ++o)
      for (size_t i = 0; i < m.inputs.size(); ++i) {
        design::BodeData b = design::bode(m, lo, hi, *points, static_cast<int>(o), static_cast<int>(i));
        const std::string l = sign < 0 ? "L at " + m.inputs[i] : m.outputs[o] + " / " + m.inputs[i];
        if (r.columns.empty()) r.columns.push_back(std::move(b.w));
        r.names.push_back(siso ? "magnitude_db" : l + " magnitude_db");
        r.names.push_back(siso ? "phase_deg" : l + " phase_deg");
        r.columns.push_back(std::move(b.magnitude_db));
        r.columns.push_back(std::move(b.phase_deg));
        labels.push_back(l);
      }
    if (labels.empty()) throw InputError({"<command line>", 0, 0}, "bode: the points give no input or no output");
    const double sample_time = m.sample_time;
    r.picture = [siso, labels, sample_time] {
      analysis::PlotSpec spec;
      spec.title = (siso ? labels[0] : std::string("Bode, each output / input")) +
                   (sample_time > 0 ? " (sampled, T = " + format_number(sample_time) + " s)" : "");
      spec.height = analysis::picture_height(2);
      analysis::PlotPanel mag;
      mag.ylabel = "magnitude [dB]", mag.show_key = !siso;
      mag.log_x = true;
      analysis::PlotPanel ph;
      ph.xlabel = "w [rad/s]", ph.ylabel = "phase [deg]", ph.show_key = false;
      ph.log_x = true;
      for (size_t c = 0; c < labels.size(); ++c) {
        const int colour = static_cast<int>(c) + 1;
        mag.lines.push_back({.x_column = 0, .column = 1 + 2 * c, .title = siso ? "" : labels[c], .colour = colour});
        ph.lines.push_back({.x_column = 0, .column = 2 + 2 * c, .colour = colour});
      }
      spec.panels = {mag, ph};
      return spec;
    };
    return r;
  };
  add_response_command(app, status, std::move(c));
}

}  // namespace blocksim::apps
