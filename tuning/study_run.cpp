#include "tuning/study_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "util/csv_table.hpp"
#include "analysis/gnuplot.hpp"
#include "analysis/metrics_report.hpp"
#include "analysis/plot_script.hpp"
#include "analysis/reversals.hpp"
#include "analysis/step_metrics.hpp"
#include "robot/loader.hpp"
#include "robot/model.hpp"
#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/graph_dot.hpp"
#include "scheduler/scope_writer.hpp"
#include "scheduler/simulator.hpp"
#include "tuning/output.hpp"
#include "tuning/physical_limit.hpp"
#include "tuning/spec.hpp"
#include "tuning/sweep.hpp"
#include "tuning/tuner.hpp"
#include "util/number_format.hpp"

namespace blocksim::tune {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// CSV cells of one line; "..." quoting with "" for a quote. Returns the cells and their 1-based columns.
std::vector<std::pair<std::string, int>> split_csv_line(const std::string& line) {
  std::vector<std::pair<std::string, int>> cells;
  std::size_t i = 0;
  while (true) {
    const int col = static_cast<int>(i) + 1;
    std::string cell;
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (i < line.size()) {
        if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          cell += '"', i += 2;
        } else if (line[i] == '"') {
          ++i;
          break;
        } else {
          cell += line[i++];
        }
      }
      while (i < line.size() && line[i] != ',') ++i;
    } else {
      while (i < line.size() && line[i] != ',') cell += line[i++];
    }
    cells.emplace_back(cell, col);
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return cells;
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError({path, 0, 0}, "cannot open '" + path + "'");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

bool parse_double(const std::string& text, double& v) {
  if (text == "nan" || text == "NaN") {
    v = std::nan("");
    return true;
  }
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

SweepTable read_sweep_csv(const std::string& path, const Spec& spec) {
  SweepTable t;
  for (const auto& a : spec.sweep.axes) t.axes.push_back(a.name);
  for (const auto& term : spec.terms) t.terms.push_back(term.name);
  const auto lines = read_lines(path);
  if (lines.empty()) throw std::runtime_error(path + ": empty sweep.csv");
  std::map<std::string, std::size_t> col;
  const auto header = split_csv_line(lines[0]);
  for (std::size_t k = 0; k < header.size(); ++k) col[header[k].first] = k;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    if (lines[r].empty()) continue;
    const auto cells = split_csv_line(lines[r]);
    const auto cell = [&](const std::string& name) {
      const auto it = col.find(name);
      return it != col.end() && it->second < cells.size() ? cells[it->second].first : std::string();
    };
    SweepRow row;
    for (const auto& a : t.axes) {
      double v = std::nan("");
      parse_double(cell(a), v);
      row.axes.push_back(v);
    }
    for (const auto& name : t.terms) {
      double v = std::nan("");
      parse_double(cell(name), v);
      row.terms[name] = v;
    }
    row.status = cell("status");
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string objective_text(const Spec& spec) {
  std::string s;
  for (const auto& t : spec.terms) {
    if (!s.empty()) s += " + ";
    s += format_number(t.weight) + " × " + to_string(t.metric) + "(" + t.scope + ": ";
    for (std::size_t k = 0; k < t.columns.size(); ++k) s += (k ? ", " : "") + t.columns[k];
    s += ")";
  }
  if (spec.scenarios.size() > 1)
    s = "mean over " + std::to_string(spec.scenarios.size()) + " scenarios of " + s;
  return s;
}

// A column of a table, with an error at the study's signal when it is missing.
std::size_t column_of(const Table& t, const std::string& name, const SourceLoc& where) {
  if (const auto c = t.find(name)) return *c;
  InputError err(where, "'" + t.file + "' has no column '" + name + "'");
  const std::string guess = closest_match(name, t.names);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  throw err;
}

class Tables {
 public:
  const Table& get(const std::string& path) {
    auto it = cache_.find(path);
    if (it == cache_.end()) it = cache_.emplace(path, read_csv_table(path)).first;
    return it->second;
  }

 private:
  std::map<std::string, Table> cache_;
};

// Runs a diagram with a parameter file; writes its scopes into `dir`. Throws on a failed run.
void run_diagram(const std::string& diagram, const std::string& params, const std::string& dir,
                 std::ostream& err) {
  const auto d = Diagram::load(diagram, ParameterSet::from_file(params));
  for (const auto& w : d->warnings()) err << w << "\n";
  Context ctx(d);
  const RunResult r = simulate(ctx, d->solver());
  write_scopes(ctx, dir, r.ok);
  if (!r.ok) throw std::runtime_error(diagram + " with " + params + ": " + r.message);
}

struct Figures {
  std::vector<std::string>* warnings;
  bool gnuplot_missing = false;

  // Returns true when the picture was written.
  bool draw(const metrics::PlotSpec& spec) {
    if (gnuplot_missing) return false;
    std::error_code ec;
    fs::remove(spec.output, ec);
    const metrics::GnuplotRun run = metrics::run_gnuplot(metrics::gnuplot_script(spec));
    if (run.status == metrics::GnuplotRun::Status::NotFound) {
      gnuplot_missing = true;
      warnings->push_back("gnuplot not found: figures skipped (apt-get install gnuplot-nox)");
      return false;
    }
    if (run.status == metrics::GnuplotRun::Status::Failed || !fs::exists(spec.output, ec)) {
      warnings->push_back(spec.output + ": gnuplot failed: " + run.messages);
      return false;
    }
    return true;
  }
};

void set_range(const std::string& range, std::optional<double>& lo, std::optional<double>& hi) {
  if (range.empty()) return;
  const auto colon = range.find(':');
  lo = std::stod(range.substr(0, colon));
  hi = std::stod(range.substr(colon + 1));
}

// The smallest 1, 2 or 5 × 10^k at or above v (0 for v <= 0): a round end for a time axis.
double nice_ceiling(double v) {
  if (!(v > 0)) return 0;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= v * (1 - 1e-12)) return m * decade;
  return 10 * decade;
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

}  // namespace

std::map<std::pair<std::string, int>, std::map<std::string, double>> read_reference_csv(
    const std::string& path) {
  std::map<std::pair<std::string, int>, std::map<std::string, double>> out;
  const auto lines = read_lines(path);
  if (lines.empty()) throw InputError({path, 1, 1}, "the reference table is empty");
  const auto header = split_csv_line(lines[0]);
  if (header.size() < 2 || header[0].first != "controller" || header[1].first != "link")
    throw InputError({path, 1, 1}, "a reference table starts with the columns controller,link");
  for (std::size_t r = 1; r < lines.size(); ++r) {
    if (lines[r].empty()) continue;
    const int line = static_cast<int>(r) + 1;
    const auto cells = split_csv_line(lines[r]);
    if (cells.size() != header.size())
      throw InputError({path, line, 1}, "row has " + std::to_string(cells.size()) + " cells, the header " +
                                            std::to_string(header.size()));
    double link = 0;
    if (!parse_double(cells[1].first, link) || link != std::floor(link) || link < 1)
      throw InputError({path, line, cells[1].second}, "link must be a whole number >= 1");
    auto& row = out[{cells[0].first, static_cast<int>(link)}];
    for (std::size_t c = 2; c < cells.size(); ++c) {
      double v = 0;
      if (cells[c].first.empty()) continue;
      if (!parse_double(cells[c].first, v))
        throw InputError({path, line, cells[c].second}, "'" + cells[c].first + "' is not a number");
      row[header[c].first] = v;
    }
  }
  return out;
}

StudyOutcome run_study(const StudyArgs& a, std::ostream& out, std::ostream& err) {
  const auto start = Clock::now();
  const StudySpec spec = load_study(a.study);
  StudyOutcome oc;
  oc.out_dir = a.out.empty() ? (fs::path("out") / spec.study).string() : a.out;
  const fs::path dir(oc.out_dir);

  // --only: the entries to include.
  std::vector<std::string> ids;
  for (const auto* list : {&spec.controllers, &spec.yardsticks})
    for (const auto& e : *list) ids.push_back(e.id);
  for (const auto& id : a.only) {
    if (find_entry(spec, id)) continue;
    InputError e({"<command line>", 0, 0}, "--only: the study has no controller or yardstick '" + id + "'");
    const std::string guess = closest_match(id, ids);
    if (!guess.empty()) e.add_note("did you mean '" + guess + "'?");
    throw e;
  }
  const auto included = [&](const StudyEntry& e) {
    return a.only.empty() || std::find(a.only.begin(), a.only.end(), e.id) != a.only.end();
  };
  std::vector<const StudyEntry*> controllers, yardsticks;
  for (const auto& e : spec.controllers)
    if (included(e)) controllers.push_back(&e);
  for (const auto& e : spec.yardsticks)
    if (included(e)) yardsticks.push_back(&e);
  if (controllers.empty())
    throw InputError({"<command line>", 0, 0}, "--only leaves no controller (the rows of the tables)");
  fs::create_directories(dir);

  StudyResults& res = oc.results;
  res.title = spec.title;
  res.setup = spec.setup;
  res.notes = spec.notes;
  res.quick = a.quick;
  res.links = spec.links;
  res.chattering_threshold = spec.chattering_threshold;
  res.robustness_terms = spec.robustness.terms;
  res.robustness_labels = spec.robustness.labels;
  if (spec.reference) {
    res.has_reference = true;
    res.reference = read_reference_csv(spec.reference->file);
    res.reference_label = spec.reference->label;
    res.reference_tables = spec.reference->tables;
  }

  // ---- tune and run ----
  std::map<std::string, EntryResult> entries;
  const auto tune_entry = [&](const StudyEntry& e) {
    if (!a.quiet) err << "== tuning " << e.name << " (" << e.tune << ")\n";
    TuneArgs t;
    t.spec = e.tune;
    t.out = (dir / "tune" / e.id).string();
    if (a.quick) t.particles = spec.quick_particles, t.iterations = spec.quick_iterations;
    t.threads = a.threads;
    t.terminal = a.terminal;
    t.quiet = a.quiet;
    std::ostringstream summary;
    const auto t0 = Clock::now();
    const TuneOutcome to = run_tune(t, summary, err);
    EntryResult r;
    r.name = e.name;
    r.id = e.id;
    r.tune.seconds = seconds_since(t0);
    write_file_atomic((dir / ("tune_" + e.id + ".txt")).string(), summary.str());
    const Spec ts = load_spec(e.tune);
    for (std::size_t k = 0; k < ts.tunables.size(); ++k)
      r.tune.parameters.push_back({ts.tunables[k].name, to.result.best_position[k], ts.tunables[k].lower,
                                   ts.tunables[k].upper, ts.tunables[k].log_scale});
    r.tune.objective = objective_text(ts);
    r.tune.best = to.result.best_value;
    r.tune.evaluations = to.result.evaluations;
    r.tune.failures = to.result.failures;
    r.tune.iterations = to.result.iterations;
    run_diagram(e.diagram, (dir / "tune" / e.id / "best.yaml").string(), (dir / "runs" / e.id).string(), err);
    entries[e.id] = std::move(r);
  };
  for (const auto* e : controllers) tune_entry(*e);
  for (const auto* e : yardsticks) tune_entry(*e);
  res.tune_seconds = seconds_since(start);

  // ---- sweeps ----
  for (const auto* e : controllers) {
    if (e->sweep.empty()) continue;
    if (!a.quiet) err << "== sweeping " << e->name << " (" << e->sweep << ")\n";
    SweepArgs s;
    s.spec = e->sweep;
    s.out = (dir / "robust" / e->id).string();
    s.params_file = (dir / "tune" / e->id / "best.yaml").string();
    s.threads = a.threads;
    s.terminal = a.terminal;
    s.quiet = true;
    std::ostringstream ignored;
    const SweepOutcome so = run_sweep(s, ignored, err);
    entries[e->id].sweep = read_sweep_csv(so.csv, load_spec(e->sweep));
  }

  // ---- measuring ----
  Tables tables;
  const auto run_file = [&](const StudyEntry& e, const std::string& file) {
    return (dir / "runs" / e.id / file).string();
  };
  std::optional<std::vector<double>> open_loop;
  for (const auto* y : yardsticks) {
    if (y->role != "open_loop") continue;
    res.has_open_loop = true;
    res.open_loop_name = y->name;
    open_loop.emplace();
    for (int i = 1; i <= spec.links; ++i) {
      const auto& t = tables.get(run_file(*y, expand(spec.position.file, i)));
      const auto yc = column_of(t, expand(spec.position.column, i), spec.position.loc);
      const auto rc = column_of(t, expand(spec.position.reference, i), spec.position.loc);
      open_loop->push_back(metrics::mean_square_error(t.column(yc), t.column(rc)));
    }
  }
  if (spec.lower_bound) {
    const StudyLowerBound& b = *spec.lower_bound;
    res.has_lower_bound = true;
    try {
      robot::RobotModel model = robot::load_robot(b.model);
      if (b.joints > 0 && b.joints < model.n)
        model = robot::reduced(model, b.joints, robot::VectorJ::Zero(model.n - b.joints));
      MotionBox box;
      const auto vec = [](const std::vector<double>& v) {
        robot::VectorJ out(static_cast<Eigen::Index>(v.size()));
        for (std::size_t k = 0; k < v.size(); ++k) out[static_cast<Eigen::Index>(k)] = v[k];
        return out;
      };
      box.q_lo = vec(b.q_lo), box.q_hi = vec(b.q_hi), box.qd_max = vec(b.qd_max), box.grid = b.grid;
      // The drives' limits come from the robot file, as the plant applies them.
      robot::VectorJ tau_max(model.n);
      for (int j = 0; j < model.n; ++j) {
        tau_max(j) = model.links[static_cast<std::size_t>(j)].tau_max;
        if (!std::isfinite(tau_max(j)))
          throw InputError(b.loc, "lower_bound: robot file '" + b.model + "' gives joint " +
                                      std::to_string(j + 1) +
                                      " no tau_max: an unlimited drive has no least MSE");
      }
      if (!a.quiet) err << "== lower bound on the MSE (" << b.model << ")\n";
      for (int i = 1; i <= spec.links; ++i) {
        const double amax = max_joint_acceleration(model, i - 1, box, tau_max);
        const DoubleIntegratorBound db = double_integrator_mse_bound(b.step, amax, b.t_end, b.dt);
        LinkBound lb;
        lb.lower = db.lower, lb.primal = db.primal, lb.a_max = amax;
        const auto k = static_cast<Eigen::Index>(i - 1);
        lb.box_q_lo = box.q_lo(k), lb.box_q_hi = box.q_hi(k), lb.box_qd_max = box.qd_max(k);
        // Where the runs went on this joint: the true angles every controller's and yardstick's run logged.
        lb.run_q_min = 1e300, lb.run_q_max = -1e300;
        for (const auto* group : {&controllers, &yardsticks}) {
          for (const auto* e : *group) {
            const auto& t = tables.get(run_file(*e, expand(spec.position.file, i)));
            const auto col = t.column(column_of(t, expand(spec.position.column, i), spec.position.loc));
            const auto time = t.column(0);
            for (std::size_t r = 0; r < col.size(); ++r) {
              lb.run_q_min = std::min(lb.run_q_min, col[r]);
              lb.run_q_max = std::max(lb.run_q_max, col[r]);
              if (r > 0 && time[r] > time[r - 1])
                lb.run_rate_max =
                    std::max(lb.run_rate_max, std::abs(col[r] - col[r - 1]) / (time[r] - time[r - 1]));
            }
          }
        }
        res.lower_bounds.push_back(lb);
      }
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& ex) {
      throw InputError(b.loc, std::string("lower_bound: ") + ex.what());
    }
  }
  res.has_tau_limit = !spec.torque_limit.empty();

  for (const auto* e : controllers) {
    EntryResult& r = entries[e->id];
    metrics::Report joint_report, torque_report;
    std::string chattering_csv = "column,reversals_per_s\n";
    for (int i = 1; i <= spec.links; ++i) {
      LinkResult l;
      const auto& pt = tables.get(run_file(*e, expand(spec.position.file, i)));
      column_of(pt, expand(spec.position.column, i), spec.position.loc);
      column_of(pt, expand(spec.position.reference, i), spec.position.loc);
      metrics::ReportOptions po;
      po.columns = {expand(spec.position.column, i)};
      po.ref = expand(spec.position.reference, i);
      const metrics::Report rp = metrics::build_report(pt, po);
      const metrics::StepMetrics& m = *rp.rows.front().step;
      l.overshoot_pct = m.overshoot_pct, l.rise_time_s = m.rise_time, l.settling_time_s = m.settling_time;
      l.mse = m.mse, l.final_error = m.final_error;
      joint_report.rows.push_back(rp.rows.front());

      const auto& tt = tables.get(run_file(*e, expand(spec.torque.file, i)));
      const std::string tcol = expand(spec.torque.column, i);
      const std::size_t tc = column_of(tt, tcol, spec.torque.loc);
      metrics::ReportOptions to;
      to.torque = {tcol};
      const metrics::Report rt = metrics::build_report(tt, to);
      l.peak_torque_nm = rt.rows.front().torque->peak_abs;
      torque_report.rows.push_back(rt.rows.front());
      l.chattering = metrics::reversals_per_s(tt.time(), tt.column(tc), spec.chattering_threshold);
      chattering_csv += tcol + "," + format_number(l.chattering) + "\n";

      const std::size_t k = static_cast<std::size_t>(i - 1);
      if (res.has_tau_limit) l.tau_limit_nm = spec.torque_limit[k];
      if (res.has_lower_bound) l.mse_lower_bound = res.lower_bounds[k].lower;
      if (open_loop) l.mse_open_loop_best = (*open_loop)[k];
      r.links.push_back(l);
    }
    write_file_atomic(run_file(*e, "joint_metrics.csv"), metrics::format_report_csv(joint_report));
    write_file_atomic(run_file(*e, "torque_metrics.csv"), metrics::format_report_csv(torque_report));
    write_file_atomic(run_file(*e, "chattering.csv"), chattering_csv);

    if (spec.cartesian) {
      const StudyCartesian& c = *spec.cartesian;
      std::string file = run_file(*e, c.file);
      if (!c.diagram.empty()) {
        const std::string cdir = (dir / "runs" / e->id / "cartesian").string();
        run_diagram(expand(c.diagram, 0, e->id), (dir / "tune" / e->id / "best.yaml").string(), cdir, err);
        file = (fs::path(cdir) / c.file).string();
      }
      const auto& ct = tables.get(file);
      for (std::size_t k = 0; k < c.columns.size(); ++k) {
        const auto yc = column_of(ct, c.columns[k], c.loc);
        const auto rc = column_of(ct, c.references[k], c.loc);
        const metrics::StepMetrics sm = metrics::step_metrics(ct.time(), ct.column(yc), ct.column(rc));
        r.cartesian.push_back(
            {c.columns[k], sm.overshoot_pct, sm.rise_time, sm.settling_time, sm.mse, sm.final_error});
      }
    }
  }
  for (const auto* e : controllers) res.controllers.push_back(entries[e->id]);
  for (const auto* e : yardsticks) res.yardsticks.push_back(entries[e->id]);

  // ---- figures ----
  // One picture per quantity with one panel per link (or, for a file name with {i}, one picture per link);
  // each controller keeps its colour in every figure; the legend is drawn once, above the panels.
  Figures fig{&oc.warnings};
  const auto chosen = [&](const StudyFigure& f) {
    std::vector<const StudyEntry*> out;
    for (const auto* e : controllers)
      if (f.controllers.empty() ||
          std::find(f.controllers.begin(), f.controllers.end(), e->name) != f.controllers.end())
        out.push_back(e);
    return out;
  };
  const auto colour_of = [&](const StudyEntry* e) {
    return static_cast<int>(std::find(controllers.begin(), controllers.end(), e) - controllers.begin()) + 1;
  };
  const auto line = [&](const StudyEntry* e, const StudySignal& sig, int i, bool reference) {
    metrics::PlotLine l;
    l.file = run_file(*e, expand(sig.file, i));
    l.column = column_of(tables.get(l.file), expand(reference ? sig.reference : sig.column, i), sig.loc);
    l.title = reference ? std::string("reference") : e->name;
    l.colour = reference ? 0 : colour_of(e);
    l.dashed = reference;
    return l;
  };
  const auto panel = [&](const StudyFigure& f, int i) {
    metrics::PlotPanel p;
    p.title = "link " + std::to_string(i);
    p.xlabel = "t [s]";
    p.ylabel = expand(f.ylabel, i);
    p.log_y = f.log_y;
    set_range(f.xrange, p.xmin, p.xmax);
    set_range(f.yrange, p.ymin, p.ymax);
    return p;
  };
  // Draws `panels_of(i)` for every link: all in one picture, or one picture per link.
  const auto draw_links = [&](const StudyFigure& f, int columns, auto&& panels_of) {
    std::vector<std::string> written;
    const bool per_link = f.file.find("{i}") != std::string::npos;
    metrics::PlotSpec p;
    const auto finish = [&](int i) {
      p.output = (dir / expand(f.file, i)).string();
      p.format = metrics::image_format_for(p.output);
      p.title = expand(f.title, i);
      p.columns = columns;
      for (std::size_t k = 0; k < p.panels.size(); ++k) {
        p.panels[k].show_key = k == 0;
        if (k > 0)
          for (auto& l : p.panels[k].lines) l.title.clear();
      }
      p.height = metrics::picture_height(static_cast<int>(
          (p.panels.size() + static_cast<std::size_t>(columns) - 1) / static_cast<std::size_t>(columns)));
      if (fig.draw(p)) written.push_back(expand(f.file, i));
      p.panels.clear();
    };
    for (int i = 1; i <= spec.links; ++i) {
      for (auto& q : panels_of(i)) p.panels.push_back(std::move(q));
      if (per_link) finish(i);
    }
    if (!per_link) finish(0);
    return written;
  };
  std::vector<std::string> step_figs, torque_figs, error_figs;
  if (a.figures) {
    if (spec.step.enabled && !chosen(spec.step).empty()) {
      // The whole horizon, and beside it the transient: the study's xrange, or else 1.5 times the latest
      // settling time of any link, rounded up to 1, 2 or 5 × 10^k (none when that is most of the horizon).
      std::optional<double> near_lo, near_hi;
      set_range(spec.step.xrange, near_lo, near_hi);
      if (!near_hi) {
        double latest = 0, horizon = 0;
        for (int i = 1; i <= spec.links; ++i)
          for (const auto* e : chosen(spec.step)) {
            const double ts = entries[e->id].links[static_cast<std::size_t>(i - 1)].settling_time_s;
            if (std::isfinite(ts)) latest = std::max(latest, ts);
            const auto t = tables.get(run_file(*e, expand(spec.position.file, i))).time();
            horizon = std::max(horizon, t.back() - t.front());
          }
        if (latest > 0 && nice_ceiling(1.5 * latest) < 0.5 * horizon)
          near_lo = 0, near_hi = nice_ceiling(1.5 * latest);
      }
      const bool zoom = near_hi.has_value();
      step_figs = draw_links(spec.step, zoom ? 2 : 1, [&](int i) {
        metrics::PlotPanel whole = panel(spec.step, i);
        whole.xmin.reset(), whole.xmax.reset();
        for (const auto* e : chosen(spec.step)) whole.lines.push_back(line(e, spec.position, i, false));
        whole.lines.push_back(line(chosen(spec.step).back(), spec.position, i, true));
        std::vector<metrics::PlotPanel> out{whole};
        if (zoom) {
          metrics::PlotPanel near = whole;
          near.xmin = near_lo, near.xmax = near_hi;
          near.title = "link " + std::to_string(i) + ", " + format_number(near.xmin.value_or(0)) + "–" +
                       format_number(*near.xmax) + " s";
          near.ylabel.clear();
          out.push_back(std::move(near));
        }
        return out;
      });
    }
    if (spec.torque_fig.enabled && !chosen(spec.torque_fig).empty()) {
      torque_figs = draw_links(spec.torque_fig, 1, [&](int i) {
        metrics::PlotPanel p = panel(spec.torque_fig, i);
        for (const auto* e : chosen(spec.torque_fig)) p.lines.push_back(line(e, spec.torque, i, false));
        if (res.has_tau_limit) {
          const double lim = spec.torque_limit[static_cast<std::size_t>(i - 1)];
          for (const double v : {lim, -lim}) {
            metrics::PlotLine l;
            l.constant = v;
            l.title = v > 0 ? "drive limit" : "";
            l.dashed = true;
            p.lines.push_back(l);
          }
        }
        return std::vector<metrics::PlotPanel>{p};
      });
    }
    if (spec.error_fig.enabled && !chosen(spec.error_fig).empty()) {
      error_figs = draw_links(spec.error_fig, 1, [&](int i) {
        metrics::PlotPanel p = panel(spec.error_fig, i);
        for (const auto* e : chosen(spec.error_fig)) {
          p.lines.push_back(line(e, spec.error, i, false));
          p.lines.back().magnitude = p.log_y;  // a log axis shows |e|
        }
        if (p.log_y && p.ylabel.empty()) p.ylabel = "|" + expand(spec.error.column, i) + "|";
        return std::vector<metrics::PlotPanel>{p};
      });
    }
    std::vector<std::string> conv;
    if (spec.convergence.enabled && !chosen(spec.convergence).empty()) {
      // convergence.csv: iteration,best,mean,...; the best solid and the swarm's mean dashed, in the
      // controller's colour.
      metrics::PlotSpec p;
      p.output = (dir / spec.convergence.file).string();
      p.format = metrics::image_format_for(p.output);
      p.title = spec.convergence.title;
      metrics::PlotPanel q;
      q.xlabel = "iteration";
      q.ylabel = spec.convergence.ylabel;
      q.log_y = spec.convergence.log_y;
      for (const auto* e : chosen(spec.convergence))
        for (const std::size_t column : {1, 2}) {
          metrics::PlotLine l;
          l.file = (dir / "tune" / e->id / "convergence.csv").string();
          l.column = column;
          l.title = e->name + (column == 1 ? " best" : " mean");
          l.colour = colour_of(e);
          l.dashed = column == 2;
          q.lines.push_back(l);
        }
      p.panels.push_back(std::move(q));
      if (fig.draw(p)) conv.push_back(spec.convergence.file);
    }
    // The report shows them one per row: step responses, convergence, torques, errors.
    for (const auto* list : {&step_figs, &conv, &torque_figs, &error_figs})
      for (const auto& f : *list) res.figures.push_back(f);
    for (const auto& d : spec.diagrams) {
      const std::string why = draw_diagram(d.diagram, (dir / d.file).string());
      if (why.empty())
        res.diagram_links.emplace_back(d.file, d.caption);
      else
        oc.warnings.push_back(why);
    }
  }

  // ---- the outputs ----
  write_file_atomic((dir / "metrics.csv").string(), metrics_csv(res));
  res.total_seconds = seconds_since(start);
  write_file_atomic((dir / "report.md").string(), study_report(res));
  for (const auto& w : oc.warnings) err << "warning: " << w << "\n";
  if (!a.quiet) {
    out << metrics_csv(res) << "\ntuning: " << format_number(std::round(res.tune_seconds * 10) / 10)
        << " s, whole study: " << format_number(std::round(res.total_seconds * 10) / 10) << " s\n"
        << "wrote " << oc.out_dir << "/: metrics.csv, report.md, figures, tune/, runs/"
        << (std::any_of(controllers.begin(), controllers.end(),
                        [](const StudyEntry* e) { return !e->sweep.empty(); })
                ? ", robust/"
                : "")
        << "\n";
  }
  return oc;
}

}  // namespace blocksim::tune
