// The study's figures: one picture per quantity with one panel per link (or, for a file name with {i}, one
// picture per link), drawn by gnuplot; each controller keeps its colour in every figure and the legend is
// drawn once, above the panels. The diagrams through Graphviz.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>

#include "analysis/gnuplot.hpp"
#include "analysis/plot_script.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/graph_dot.hpp"
#include "tuning/output.hpp"
#include "tuning/study/phases.hpp"
#include "util/number_format.hpp"

namespace blocksim::tuning {

namespace fs = std::filesystem;

namespace {

void set_range(const std::string& range, std::optional<double>& lo, std::optional<double>& hi) {
  if (range.empty()) return;
  const auto colon = range.find(':');
  lo = std::stod(range.substr(0, colon));
  hi = std::stod(range.substr(colon + 1));
}

// Graphviz: the diagram as DOT, rendered by `dot` for .svg/.png. Returns "" or why it was skipped.
std::string draw_diagram(const std::string& diagram, const std::string& out) {
  const std::string dot = to_dot(*Diagram::load(diagram));
  const std::string ext = fs::path(out).extension().string();
  const std::string dot_path = ext == ".dot" ? out : out + ".dot.tmp";
  write_file_atomic(dot_path, dot);
  if (ext == ".dot") return "";
  if (std::system("command -v dot >/dev/null 2>&1") != 0) {
    fs::remove(dot_path);
    return "Graphviz's dot not found: " + out + " skipped (apt-get install graphviz)";
  }
  const std::string command = "dot -T" + ext.substr(1) + " -o '" + out + "' '" + dot_path + "'";
  const int rc = std::system(command.c_str());
  fs::remove(dot_path);
  return rc == 0 ? "" : "dot failed to render " + out;
}

using Panels = std::function<std::vector<analysis::PlotPanel>(int link)>;

// The pictures of one study, in a study state: what they share (colours, panels, lines) and gnuplot.
class Figures {
 public:
  explicit Figures(StudyState& s) : s_(s) {}

  std::vector<std::string> step();
  std::vector<std::string> torque();
  std::vector<std::string> error();
  std::vector<std::string> convergence();
  std::vector<std::string> tracking();

 private:
  bool draw(const analysis::PlotSpec& spec);
  std::vector<const StudyEntry*> chosen(const StudyFigure& f) const;
  int colour_of(const StudyEntry* e) const;
  // `folder`: where the entry's scope files are (default: its run, DIR/runs/ID).
  analysis::PlotLine line(const StudyEntry* e, const StudySignal& sig, int i, bool reference,
                          const std::string& folder = "");
  analysis::PlotPanel panel(const StudyFigure& f, int i) const;
  std::vector<std::string> draw_links(const StudyFigure& f, int columns, const Panels& panels_of);
  std::optional<double> step_zoom_end(std::optional<double>& lo);

  StudyState& s_;
  bool gnuplot_missing_ = false;
};

// Returns true when the picture was written.
bool Figures::draw(const analysis::PlotSpec& spec) {
  if (gnuplot_missing_) return false;
  std::error_code ec;
  fs::remove(spec.output, ec);
  const analysis::GnuplotRun run = analysis::run_gnuplot(analysis::gnuplot_script(spec));
  if (run.status == analysis::GnuplotRun::Status::NotFound) {
    gnuplot_missing_ = true;
    s_.oc.warnings.push_back("gnuplot not found: figures skipped (apt-get install gnuplot-nox)");
    return false;
  }
  if (run.status == analysis::GnuplotRun::Status::Failed || !fs::exists(spec.output, ec)) {
    s_.oc.warnings.push_back(spec.output + ": gnuplot failed: " + run.messages);
    return false;
  }
  return true;
}

std::vector<const StudyEntry*> Figures::chosen(const StudyFigure& f) const {
  std::vector<const StudyEntry*> out;
  for (const auto* e : s_.controllers)
    if (f.controllers.empty() ||
        std::find(f.controllers.begin(), f.controllers.end(), e->name) != f.controllers.end())
      out.push_back(e);
  return out;
}

int Figures::colour_of(const StudyEntry* e) const {
  const auto& c = s_.controllers;
  return static_cast<int>(std::find(c.begin(), c.end(), e) - c.begin()) + 1;
}

analysis::PlotLine Figures::line(const StudyEntry* e, const StudySignal& sig, int i, bool reference,
                                 const std::string& folder) {
  analysis::PlotLine l;
  l.file = folder.empty() ? s_.run_file(*e, expand(sig.file, i))
                          : (fs::path(folder) / expand(sig.file, i)).string();
  l.column = column_of(s_.tables.get(l.file), expand(reference ? sig.reference : sig.column, i), sig.loc);
  l.title = reference ? std::string("reference") : e->name;
  l.colour = reference ? 0 : colour_of(e);
  l.dashed = reference;
  return l;
}

analysis::PlotPanel Figures::panel(const StudyFigure& f, int i) const {
  analysis::PlotPanel p;
  p.title = "link " + std::to_string(i);
  p.xlabel = "t [s]";
  p.ylabel = expand(f.ylabel, i);
  p.log_y = f.log_y;
  set_range(f.xrange, p.xmin, p.xmax);
  set_range(f.yrange, p.ymin, p.ymax);
  return p;
}

// Draws `panels_of(i)` for every link: all in one picture, or one picture per link. Returns the files
// written.
std::vector<std::string> Figures::draw_links(const StudyFigure& f, int columns, const Panels& panels_of) {
  std::vector<std::string> written;
  const bool per_link = f.file.find("{i}") != std::string::npos;
  analysis::PlotSpec p;
  const auto finish = [&](int i) {
    p.output = (s_.dir / expand(f.file, i)).string();
    p.format = analysis::image_format_for(p.output);
    p.title = expand(f.title, i);
    p.columns = columns;
    for (std::size_t k = 0; k < p.panels.size(); ++k) {
      p.panels[k].show_key = k == 0;
      if (k > 0)
        for (auto& l : p.panels[k].lines) l.title.clear();
    }
    p.height = analysis::picture_height(static_cast<int>(
        (p.panels.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns)));
    if (draw(p)) written.push_back(expand(f.file, i));
    p.panels.clear();
  };
  for (int i = 1; i <= s_.spec.links; ++i) {
    for (auto& q : panels_of(i)) p.panels.push_back(std::move(q));
    if (per_link) finish(i);
  }
  if (!per_link) finish(0);
  return written;
}

// The transient's time axis beside the whole horizon: the study's xrange, or else 1.5 times the latest
// settling time of any link, rounded up to 1, 2 or 5 × 10^k (none when that is most of the horizon).
std::optional<double> Figures::step_zoom_end(std::optional<double>& lo) {
  std::optional<double> hi;
  set_range(s_.spec.step.xrange, lo, hi);
  if (hi) return hi;
  double latest = 0, horizon = 0;
  for (int i = 1; i <= s_.spec.links; ++i)
    for (const auto* e : chosen(s_.spec.step)) {
      const double ts = s_.entries[e->id].links[static_cast<std::size_t>(i - 1)].settling_time_s;
      if (std::isfinite(ts)) latest = std::max(latest, ts);
      const auto t = s_.tables.get(s_.run_file(*e, expand(s_.spec.position.file, i))).time();
      horizon = std::max(horizon, t.back() - t.front());
    }
  if (latest > 0 && nice_ceiling(1.5 * latest) < 0.5 * horizon) lo = 0, hi = nice_ceiling(1.5 * latest);
  return hi;
}

std::vector<std::string> Figures::step() {
  const StudyFigure& f = s_.spec.step;
  if (!f.enabled || chosen(f).empty()) return {};
  std::optional<double> near_lo;
  const std::optional<double> near_hi = step_zoom_end(near_lo);
  const bool zoom = near_hi.has_value();
  return draw_links(f, zoom ? 2 : 1, [&](int i) {
    analysis::PlotPanel whole = panel(f, i);
    whole.xmin.reset(), whole.xmax.reset();
    for (const auto* e : chosen(f)) whole.lines.push_back(line(e, s_.spec.position, i, false));
    whole.lines.push_back(line(chosen(f).back(), s_.spec.position, i, true));
    std::vector<analysis::PlotPanel> out{whole};
    if (zoom) {
      analysis::PlotPanel near = whole;
      near.xmin = near_lo, near.xmax = near_hi;
      near.title = "link " + std::to_string(i) + ", " + format_number(near.xmin.value_or(0)) + "–" +
                   format_number(*near.xmax) + " s";
      near.ylabel.clear();
      out.push_back(std::move(near));
    }
    return out;
  });
}

std::vector<std::string> Figures::torque() {
  const StudyFigure& f = s_.spec.torque_fig;
  if (!f.enabled || chosen(f).empty()) return {};
  return draw_links(f, 1, [&](int i) {
    analysis::PlotPanel p = panel(f, i);
    for (const auto* e : chosen(f)) p.lines.push_back(line(e, s_.spec.torque, i, false));
    if (s_.res().has_tau_limit) {
      const double lim = s_.spec.torque_limit[static_cast<std::size_t>(i - 1)];
      for (const double v : {lim, -lim}) {
        analysis::PlotLine l;
        l.constant = v;
        l.title = v > 0 ? "drive limit" : "";
        l.dashed = true;
        p.lines.push_back(l);
      }
    }
    return std::vector<analysis::PlotPanel>{p};
  });
}

std::vector<std::string> Figures::error() {
  const StudyFigure& f = s_.spec.error_fig;
  if (!f.enabled || chosen(f).empty()) return {};
  return draw_links(f, 1, [&](int i) {
    analysis::PlotPanel p = panel(f, i);
    for (const auto* e : chosen(f)) {
      p.lines.push_back(line(e, s_.spec.error, i, false));
      p.lines.back().magnitude = p.log_y;  // a log axis shows |e|
    }
    if (p.log_y && p.ylabel.empty()) p.ylabel = "|" + expand(s_.spec.error.column, i) + "|";
    return std::vector<analysis::PlotPanel>{p};
  });
}

// convergence.csv: iteration,best,mean,...; the best solid and the swarm's mean dashed, in the controller's
// colour.
std::vector<std::string> Figures::convergence() {
  const StudyFigure& f = s_.spec.convergence;
  if (!f.enabled || chosen(f).empty()) return {};
  analysis::PlotSpec p;
  p.output = (s_.dir / f.file).string();
  p.format = analysis::image_format_for(p.output);
  p.title = f.title;
  analysis::PlotPanel q;
  q.xlabel = "iteration";
  q.ylabel = f.ylabel;
  q.log_y = f.log_y;
  for (const auto* e : chosen(f))
    for (const std::size_t column : {1, 2}) {
      analysis::PlotLine l;
      l.file = (s_.dir / "tune" / e->id / "convergence.csv").string();
      l.column = column;
      l.title = e->name + (column == 1 ? " best" : " mean");
      l.colour = colour_of(e);
      l.dashed = column == 2;
      q.lines.push_back(l);
    }
  p.panels.push_back(std::move(q));
  if (draw(p)) return {f.file};
  return {};
}

}  // namespace

double nice_ceiling(double v) {
  if (!(v > 0)) return 0;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= v * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

std::vector<std::string> Figures::tracking() {
  if (!s_.spec.tracking) return {};
  const StudyFigure& f = s_.spec.tracking->figure;
  if (!f.enabled || chosen(f).empty()) return {};
  return draw_links(f, 1, [&](int i) {
    analysis::PlotPanel p = panel(f, i);
    for (const auto* e : chosen(f)) {
      p.lines.push_back(line(e, s_.spec.error, i, false, tracking_dir(s_, *e)));
      p.lines.back().magnitude = p.log_y;
    }
    return std::vector<analysis::PlotPanel>{p};
  });
}

void draw_figures(StudyState& s) {
  Figures fig(s);
  const std::vector<std::string> step = fig.step(), torque = fig.torque(), error = fig.error(),
                                 conv = fig.convergence();
  // The report shows them one per row: step responses, convergence, torques, errors.
  for (const auto* list : {&step, &conv, &torque, &error})
    for (const auto& f : *list) s.res().figures.push_back(f);
  s.res().tracking_figures = fig.tracking();  // shown with the tracking table
  for (const auto& d : s.spec.diagrams) {
    const std::string why = draw_diagram(d.diagram, (s.dir / d.file).string());
    if (why.empty())
      s.res().diagram_links.emplace_back(d.file, d.caption);
    else
      s.oc.warnings.push_back(why);
  }
}

}  // namespace blocksim::tuning
