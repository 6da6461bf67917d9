// The loop margins of the study (`margins:`): each named controller's diagram with its tuned parameters,
// linearised about each pose with one joint's loop opened (design/linearize.hpp), its gain, phase and delay
// margins (design/frequency.hpp), and a Bode figure of every loop at the last pose.
#include <cmath>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <sstream>

#include "analysis/gnuplot.hpp"
#include "analysis/plot_script.hpp"
#include "design/frequency.hpp"
#include "design/linearize.hpp"
#include "tuning/study/phases.hpp"

namespace blocksim::tuning {

namespace fs = std::filesystem;

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + std::string("`") + x + "`";
  return s;
}

}  // namespace

void measure_margins(StudyState& s) {
  if (!s.spec.margins) return;
  const StudyMargins& spec = *s.spec.margins;
  s.res().margins_loop = "`" + spec.loop + "[i-1]`";
  s.res().margins_assumptions = spec.set.empty() ? "the diagram as it runs" : join(spec.set);
  analysis::PlotPanel mag, ph;
  mag.ylabel = "|L| [dB]", mag.log_x = true;
  ph.xlabel = "w [rad/s]", ph.ylabel = "arg L [deg]", ph.log_x = true, ph.show_key = false;
  int colour = 0;
  for (const auto* e : s.controllers) {
    if (std::find(spec.controllers.begin(), spec.controllers.end(), e->name) == spec.controllers.end()) continue;
    const fs::path dir = s.dir / "runs" / e->id / "margins";
    fs::create_directories(dir);
    EntryResult& r = s.entries[e->id];
    r.margins.clear();
    for (std::size_t k = 0; k < spec.poses.size(); ++k) {
      const StudyPose& pose = spec.poses[k];
      ParameterSet set = ParameterSet::from_file(s.best_file(*e));
      set.append(ParameterSet::from_set_args(spec.set));
      set.append(ParameterSet::from_set_args(pose.set));
      const auto d = Diagram::load(e->diagram, set);
      for (int i = 1; i <= s.spec.links; ++i) {
        const std::string point = spec.loop + "[" + std::to_string(i - 1) + "]";
        design::LinearizeOptions o;
        o.in = o.out = o.open = {point};
        o.at = pose.at;
        design::DiagramFunction f(d, o, d->solver());
        design::LinearModel m = f.linearize(f.x0(), Eigen::VectorXd::Zero(f.nu()));
        m.C = -m.C, m.D = -m.D;  // L = -T: negative feedback
        double lo = 0, hi = 0;
        design::default_range(m, lo, hi);
        const design::Margins g = design::margins(m, lo, hi);
        // The closed loop: the same point, nothing opened.
        design::LinearizeOptions c = o;
        c.open.clear();
        design::DiagramFunction fc(d, c, d->solver());
        double radius = 0;
        for (const auto& z : design::poles(fc.linearize(fc.x0(), Eigen::VectorXd::Zero(fc.nu())))) radius = std::max(radius, std::abs(z));
        r.margins.push_back({pose.name, i, g.upper_gain_margin_db, g.upper_phase_crossover, g.phase_margin, g.gain_crossover,
                             g.delay_margin, radius});
        if (k + 1 != spec.poses.size()) continue;
        // The last pose's Bode data: from a decade below the gain crossovers to Nyquist.
        design::BodeData b = design::bode(m, 1.0, hi, 400);
        // Unwrapped from its first frequency, a curve may sit a turn away from the others: shift it by whole
        // turns so that its phase at the gain crossover lies in (-360, 0], where -180 + PM is read.
        if (std::isfinite(g.gain_crossover)) {
          const double at = std::arg(design::response(m, g.gain_crossover)) * 180 / std::numbers::pi;  // (-180, 180]
          std::size_t j = 0;
          while (j + 1 < b.w.size() && b.w[j] < g.gain_crossover) ++j;
          const double want = at > 0 ? at - 360 : at;
          const double turns = std::round((want - b.phase_deg[j]) / 360);
          for (double& v : b.phase_deg) v += 360 * turns;
        }
        const std::string csv = (dir / ("bode_" + pose.name + "_link" + std::to_string(i) + ".csv")).string();
        std::ofstream out(csv);
        out.precision(10);
        out << "w_rad_s,magnitude_db,phase_deg\n";
        for (std::size_t j = 0; j < b.w.size(); ++j) out << b.w[j] << "," << b.magnitude_db[j] << "," << b.phase_deg[j] << "\n";
        ++colour;
        const std::string title = e->name + " link " + std::to_string(i);
        const bool dashed = e != s.controllers.front();  // one controller solid, the other dashed
        mag.lines.push_back({.file = csv, .x_column = 0, .column = 1, .title = title, .colour = colour, .dashed = dashed});
        ph.lines.push_back({.file = csv, .x_column = 0, .column = 2, .colour = colour, .dashed = dashed});
      }
    }
  }
  if (!spec.figure.enabled || mag.lines.empty()) return;
  mag.lines.push_back({.constant = 0.0, .colour = 0, .dashed = true});
  ph.lines.push_back({.constant = -180.0, .colour = 0, .dashed = true});
  analysis::PlotSpec p;
  p.output = (s.dir / spec.figure.file).string();
  p.format = analysis::image_format_for(p.output);
  p.title = spec.figure.title + " (" + spec.poses.back().name + " pose)";
  p.height = analysis::picture_height(2);
  p.panels = {mag, ph};
  std::error_code ec;
  fs::remove(p.output, ec);
  const analysis::GnuplotRun run = analysis::run_gnuplot(analysis::gnuplot_script(p));
  if (run.status != analysis::GnuplotRun::Status::Ok || !fs::exists(p.output, ec)) {
    s.oc.warnings.push_back(p.output + ": the margins figure was not drawn: " + run.messages);
    return;
  }
  s.res().margins_figures = {spec.figure.file};
}

}  // namespace blocksim::tuning
