#include "tuning/study_report.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "util/number_format.hpp"

namespace blocksim::tuning {

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string csv_number(double v) {
  return std::isnan(v) ? "nan" : format_number(v);
}

std::string note(const StudyResults& r, const std::string& section) {
  const auto it = r.notes.find(section);
  if (it == r.notes.end() || it->second.empty()) return "";
  std::string s = it->second;
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s + "\n\n";
}

struct Criterion {
  const char* column;
  const char* label;
  double LinkResult::*field;
};
constexpr Criterion kCriteria[] = {
    {"overshoot_pct", "Overshoot %", &LinkResult::overshoot_pct},
    {"rise_time_s", "Rise time (s)", &LinkResult::rise_time_s},
    {"settling_time_s", "Settling time (s)", &LinkResult::settling_time_s},
    {"mse", "MSE", &LinkResult::mse},
    {"final_error", "Final error (rad)", &LinkResult::final_error},
};

std::optional<double> reference_value(const StudyResults& r, const std::string& name, int link,
                                      const std::string& column) {
  const auto it = r.reference.find({name, link});
  if (it == r.reference.end()) return std::nullopt;
  const auto c = it->second.find(column);
  if (c == it->second.end()) return std::nullopt;
  return c->second;
}

std::string ref_cell(std::optional<double> v) {
  return v ? fmt4(*v) : "–";
}

double mean_over_links(const EntryResult& e, double LinkResult::*field) {
  double s = 0;
  for (const auto& l : e.links) s += l.*field;
  return e.links.empty() ? std::nan("") : s / static_cast<double>(e.links.size());
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? sep : "") + v[k];
  return s;
}

}  // namespace

std::string fmt4(double v) {
  return std::isnan(v) ? "never" : fmt("%.4g", v);
}

bool at_least_as_good(double ours, std::optional<double> reference) {
  if (std::isnan(ours)) return false;
  if (!reference || std::isnan(*reference)) return true;
  return ours <= *reference;
}

int bound_flag(const TunedParameter& p, double fraction) {
  double lo = p.lower, hi = p.upper, v = p.value;
  if (p.log_scale && lo > 0 && v > 0) lo = std::log(lo), hi = std::log(hi), v = std::log(v);
  const double range = hi - lo;
  if (!(range > 0)) return 0;
  // A hair of slack, so that a value written as exactly 1 % (in decimal, or through log/exp) counts.
  const double limit = fraction * (1 + 1e-9);
  if ((v - lo) / range <= limit) return -1;
  if ((hi - v) / range <= limit) return 1;
  return 0;
}

std::vector<std::string> metrics_columns(const StudyResults& r) {
  std::vector<std::string> c = {"controller",      "link", "overshoot_pct", "rise_time_s",
                                "settling_time_s", "mse",  "final_error",   "peak_torque_nm"};
  if (r.has_tau_limit) c.push_back("tau_limit_nm");
  c.push_back("chattering");
  if (r.has_lower_bound) c.push_back("mse_lower_bound");
  if (r.has_open_loop) c.push_back("mse_open_loop_best");
  return c;
}

std::string metrics_csv(const StudyResults& r) {
  std::string s = join(metrics_columns(r), ",") + "\n";
  for (const auto& e : r.controllers) {
    for (std::size_t k = 0; k < e.links.size(); ++k) {
      const LinkResult& l = e.links[k];
      s += e.name + "," + std::to_string(k + 1);
      for (const double v :
           {l.overshoot_pct, l.rise_time_s, l.settling_time_s, l.mse, l.final_error, l.peak_torque_nm})
        s += "," + csv_number(v);
      if (r.has_tau_limit) s += "," + csv_number(l.tau_limit_nm.value_or(std::nan("")));
      s += "," + csv_number(l.chattering);
      if (r.has_lower_bound) s += "," + csv_number(l.mse_lower_bound.value_or(std::nan("")));
      if (r.has_open_loop) s += "," + csv_number(l.mse_open_loop_best.value_or(std::nan("")));
      s += "\n";
    }
  }
  return s;
}

std::string study_report(const StudyResults& r) {
  std::string s = "# " + r.title + "\n\n";
  if (r.quick)
    s += "> **Short-budget run** (`--quick`): the numbers below are not the study's budget. Run without "
         "`--quick` for the real ones.\n\n";
  if (!r.setup.empty()) {
    std::string setup = r.setup;
    while (!setup.empty() && setup.back() == '\n') setup.pop_back();
    s += setup + "\n\n";
  }
  s += "Wall time: tuning " + fmt("%.1f", r.tune_seconds) + " s, whole study " +
       fmt("%.1f", r.total_seconds) + " s (after the build).\n\n";

  // ---- per link: ours beside the reference ----
  const bool ref = r.has_reference;
  for (int link = 1; link <= r.links; ++link) {
    s += "## Link " + std::to_string(link);
    if (ref && static_cast<std::size_t>(link) <= r.reference_tables.size())
      s += " (" + r.reference_label + " " + r.reference_tables[static_cast<std::size_t>(link - 1)] + ")";
    s += "\n\n| criterion |";
    for (const auto& e : r.controllers)
      s += ref ? " " + e.name + " " + r.reference_label + " | " + e.name + " ours |" : " " + e.name + " |";
    s += "\n|---|";
    for (std::size_t c = 0; c < r.controllers.size(); ++c) s += ref ? "---:|---:|" : "---:|";
    s += "\n";
    const auto row = [&](const std::string& label, auto&& cell) {
      s += "| " + label + " |";
      for (const auto& e : r.controllers) {
        const LinkResult& l = e.links[static_cast<std::size_t>(link - 1)];
        s += cell(e, l);
      }
      s += "\n";
    };
    for (const Criterion& c : kCriteria) {
      row(c.label, [&](const EntryResult& e, const LinkResult& l) {
        const double ours = l.*c.field;
        if (!ref) return " " + fmt4(ours) + " |";
        const auto p = reference_value(r, e.name, link, c.column);
        return " " + ref_cell(p) + " | " + fmt4(ours) + (at_least_as_good(ours, p) ? " ✓" : "") + " |";
      });
    }
    const std::string dash = ref ? " – |" : "";
    std::string peak_label = "Peak torque (N m)";
    if (r.has_tau_limit) {
      const LinkResult l0 =
          r.controllers.empty() ? LinkResult{} : r.controllers[0].links[static_cast<std::size_t>(link - 1)];
      if (l0.tau_limit_nm) peak_label = "Peak torque (N m; the drive's limit " + fmt4(*l0.tau_limit_nm) + ")";
    }
    row(peak_label, [&](const EntryResult&, const LinkResult& l) {
      std::string cell = fmt4(l.peak_torque_nm);
      if (l.tau_limit_nm) cell += " (" + fmt("%.3g", l.peak_torque_nm / *l.tau_limit_nm) + "× limit)";
      return dash + " " + cell + " |";
    });
    row("Chattering (torque reversals/s)",
        [&](const EntryResult&, const LinkResult& l) { return dash + " " + fmt4(l.chattering) + " |"; });
    if (r.has_lower_bound)
      row("MSE / lower bound", [&](const EntryResult&, const LinkResult& l) {
        return dash + " " + (l.mse_lower_bound ? fmt4(l.mse / *l.mse_lower_bound) : std::string("–")) + " |";
      });
    if (r.has_open_loop)
      row("MSE / best open loop", [&](const EntryResult&, const LinkResult& l) {
        return dash + " " + (l.mse_open_loop_best ? fmt4(l.mse / *l.mse_open_loop_best) : std::string("–")) +
               " |";
      });
    s += "\n";
    if (r.has_lower_bound || r.has_open_loop) {
      const LinkResult& l0 = r.controllers.front().links[static_cast<std::size_t>(link - 1)];
      if (r.has_lower_bound && l0.mse_lower_bound) {
        s += "Lower bound on the MSE of link " + std::to_string(link) + ": " + fmt4(*l0.mse_lower_bound);
        if (static_cast<std::size_t>(link) <= r.lower_bounds.size()) {
          const LinkBound& b = r.lower_bounds[static_cast<std::size_t>(link - 1)];
          s += " (the relaxation's best trajectory: " + fmt4(b.primal) +
               "; a double integrator at a_max = " + fmt4(b.a_max) +
               " rad/s², the most the drives give over q in [" + fmt4(b.box_q_lo) + ", " + fmt4(b.box_q_hi) +
               "] rad, |q'| <= " + fmt4(b.box_qd_max) + " rad/s). ";
          s += b.runs_inside() ? "Every run here stays inside that box"
                               : "⚠ A run here leaves that box, so the bound does not cover it";
          s += " (q in [" + fmt4(b.run_q_min) + ", " + fmt4(b.run_q_max) + "] rad, |q'| up to " +
               fmt4(b.run_rate_max) + " rad/s)";
        }
        s += r.has_open_loop ? ". " : ".\n\n";
      }
      if (r.has_open_loop && l0.mse_open_loop_best)
        s += "Best open-loop MSE (" + r.open_loop_name + "): " + fmt4(*l0.mse_open_loop_best) + ".\n\n";
    }
  }
  if (ref)
    s += "✓ marks a criterion where ours is at least as good as the " + r.reference_label +
         "'s (smaller is better for every criterion).\n\n";
  s += note(r, "links");

  // ---- tuned parameters ----
  s += "## Tuned parameters and PSO best objective\n\n";
  const auto params = [&](const EntryResult& e, const std::string& what) {
    s += "### " + e.name + what + "\n\n";
    s += "| parameter | value | lower | upper | scale | on a bound |\n|---|---:|---:|---:|---|---|\n";
    for (const auto& p : e.tune.parameters) {
      const int f = bound_flag(p);
      s += "| `" + p.name + "` | " + fmt("%.6g", p.value) + " | " + fmt("%.6g", p.lower) + " | " +
           fmt("%.6g", p.upper) + " | " + (p.log_scale ? "log" : "linear") + " | " +
           (f < 0   ? "⚠ lower"
            : f > 0 ? "⚠ upper"
                    : "") +
           " |\n";
    }
    s += "\nPSO best objective (" + e.tune.objective + "): " + fmt("%.6g", e.tune.best) + " after " +
         std::to_string(e.tune.evaluations) + " evaluations in " + std::to_string(e.tune.iterations) +
         " iterations (" + std::to_string(e.tune.failures) + " failed runs), " + fmt("%.1f", e.tune.seconds) +
         " s.\n\n";
  };
  for (const auto& e : r.controllers) params(e, "");
  for (const auto& e : r.yardsticks) params(e, " (yardstick)");
  s += "⚠ marks a parameter within 1 % of a bound of its search range (of the log range for `scale: log`): "
       "the optimum may lie outside the range.\n\n";
  s += note(r, "parameters");

  // ---- where ours is worse ----
  if (ref) {
    s += "## Where ours is worse, and why\n\n";
    int n = 0;
    for (const auto& e : r.controllers) {
      std::string worse;
      for (int link = 1; link <= r.links; ++link) {
        const LinkResult& l = e.links[static_cast<std::size_t>(link - 1)];
        for (const Criterion& c : kCriteria) {
          const auto p = reference_value(r, e.name, link, c.column);
          if (!p) continue;
          const double ours = l.*c.field;
          if (!at_least_as_good(ours, p))
            worse += " link " + std::to_string(link) + " " + c.label + " (" + fmt4(ours) + " vs " + fmt4(*p) +
                     ");";
        }
      }
      if (!worse.empty()) s += "- **" + e.name + "**:" + worse + "\n", ++n;
    }
    if (n == 0)
      s += "- Nowhere: ours is at least as good on every criterion of the " + r.reference_label + ".\n";
    s += "\n" + note(r, "worse");
  }

  // ---- ordering ----
  if (!r.controllers.empty()) {
    s += "## The ordering\n\n";
    const auto best_of = [&](auto&& value) {
      std::size_t best = 0;
      for (std::size_t k = 1; k < r.controllers.size(); ++k)
        if (value(r.controllers[k]) < value(r.controllers[best])) best = k;
      return best;
    };
    const auto mse = [&](const EntryResult& e) { return mean_over_links(e, &LinkResult::mse); };
    const std::size_t b = best_of(mse);
    s +=
        "- Best MSE (mean of the " + std::to_string(r.links) + " links): **" + r.controllers[b].name + "** (";
    for (std::size_t k = 0; k < r.controllers.size(); ++k)
      s += (k ? ", " : "") + r.controllers[k].name + " " + fmt4(mse(r.controllers[k]));
    s += ")";
    if (ref) {
      std::string rb;
      double rv = std::numeric_limits<double>::infinity();
      for (const auto& e : r.controllers) {
        double sum = 0;
        int count = 0;
        for (int link = 1; link <= r.links; ++link)
          if (const auto p = reference_value(r, e.name, link, "mse")) sum += *p, ++count;
        if (count == r.links && sum / count < rv) rv = sum / count, rb = e.name;
      }
      if (!rb.empty())
        s += rb == r.controllers[b].name ? " — as in the " + r.reference_label + "."
                                         : " — the " + r.reference_label + "'s best is " + rb + ".";
    }
    s += "\n- Chattering (torque direction reversals of at least " + fmt("%g", r.chattering_threshold) +
         " N m per second, mean of the links): ";
    for (std::size_t k = 0; k < r.controllers.size(); ++k)
      s += (k ? ", " : "") + r.controllers[k].name + " " +
           fmt("%.3g", mean_over_links(r.controllers[k], &LinkResult::chattering));
    s += ".\n\n" + note(r, "ordering");
  }

  // ---- robustness ----
  std::vector<const EntryResult*> swept;
  for (const auto& e : r.controllers)
    if (e.sweep) swept.push_back(&e);
  if (!swept.empty()) {
    s += "## Robustness\n\n";
    const SweepTable& first = *swept.front()->sweep;
    const std::vector<std::string> terms = r.robustness_terms.empty() ? first.terms : r.robustness_terms;
    const auto label = [&](const std::string& n) {
      const auto it = r.robustness_labels.find(n);
      return it == r.robustness_labels.end() ? n : it->second;
    };
    s += "|";
    for (const auto& a : first.axes) s += " " + label(a) + " |";
    for (const auto& t : terms)
      for (const auto* e : swept) s += " " + e->name + " " + label(t) + " |";
    s += "\n|";
    for (std::size_t k = 0; k < first.axes.size() + terms.size() * swept.size(); ++k) s += "---:|";
    s += "\n";
    for (std::size_t row = 0; row < first.rows.size(); ++row) {
      s += "|";
      for (const double v : first.rows[row].axes) s += " " + fmt("%g", v) + " |";
      for (const auto& t : terms)
        for (const auto* e : swept) {
          const SweepTable& sw = *e->sweep;
          std::string cell = "–";
          if (row < sw.rows.size()) {
            const auto it = sw.rows[row].terms.find(t);
            if (it != sw.rows[row].terms.end() && std::isfinite(it->second))
              cell = fmt("%.3g", it->second);
            else if (sw.rows[row].status != "ok")
              cell = sw.rows[row].status;
          }
          s += " " + cell + " |";
        }
      s += "\n";
    }
    s += "\n" + note(r, "robustness");
  }

  // ---- Cartesian ----
  bool any_cartesian = false;
  for (const auto& e : r.controllers) any_cartesian = any_cartesian || !e.cartesian.empty();
  if (any_cartesian) {
    s += "## Tool position (Cartesian)\n\n| controller | axis | overshoot % | rise time (s) | settling time "
         "(s) | "
         "MSE | final error |\n|---|---|---:|---:|---:|---:|---:|\n";
    for (const auto& e : r.controllers)
      for (const auto& a : e.cartesian)
        s += "| " + e.name + " | " + a.axis + " | " + fmt4(a.overshoot_pct) + " | " + fmt4(a.rise_time_s) +
             " | " + fmt4(a.settling_time_s) + " | " + fmt4(a.mse) + " | " + fmt4(a.final_error) + " |\n";
    s += "\n" + note(r, "cartesian");
  }

  // ---- tracking ----
  bool any_tracking = false;
  for (const auto& e : r.controllers) any_tracking = any_tracking || !e.tracking.empty();
  if (any_tracking) {
    s += "## Tracking a smooth reference\n\n| controller | link | RMS error (rad) | peak error (rad) | peak "
         "torque "
         "(N m) |" +
         std::string(r.has_tau_limit ? " limit (N m) |" : "") + "\n|---|---:|---:|---:|---:|" +
         (r.has_tau_limit ? "---:|" : "") + "\n";
    for (const auto& e : r.controllers)
      for (std::size_t k = 0; k < e.tracking.size(); ++k) {
        const TrackingLink& l = e.tracking[k];
        s += "| " + e.name + " | " + std::to_string(k + 1) + " | " + fmt4(l.rms_error) + " | " +
             fmt4(l.peak_error) + " | " + fmt4(l.peak_torque_nm) + " |";
        if (r.has_tau_limit) s += " " + ref_cell(l.tau_limit_nm) + " |";
        s += "\n";
      }
    s += "\n";
    for (const auto& f : r.tracking_figures) s += "![](" + f + ")\n\n";
    s += note(r, "tracking");
  }

  // ---- margins ----
  bool any_margins = false;
  for (const auto& e : r.controllers) any_margins = any_margins || !e.margins.empty();
  if (any_margins) {
    s += "## Loop margins\n\nEach joint's loop opened at " + r.margins_loop +
         " (the others closed), linearised about each pose with the tuned parameters (" + r.margins_assumptions +
         "): a sampled model at the controller's rate, its margins over 0 to the Nyquist frequency "
         "(`blocksim margins`; the gain margin is the upper one, how far the loop gain may rise).\n\n| controller | pose | link | gain margin (dB) | at (rad/s) | phase margin (deg) | "
         "at (rad/s) | delay margin (ms) | closed loop max \\|z\\| |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    const auto cell = [](double v) { return std::isnan(v) ? std::string("–") : std::isinf(v) ? std::string("∞") : fmt("%.4g", v); };
    for (const auto& e : r.controllers)
      for (const LoopMargins& l : e.margins)
        s += "| " + e.name + " | " + l.pose + " | " + std::to_string(l.link) + " | " + cell(l.gain_margin_db) + " | " +
             cell(l.phase_crossover) + " | " + cell(l.phase_margin_deg) + " | " + cell(l.gain_crossover) + " | " +
             cell(1000 * l.delay_margin_s) + " | " + fmt("%.7g", l.closed_loop_radius) + " |\n";
    s += "\n";
    for (const auto& f : r.margins_figures) s += "![](" + f + ")\n\n";
    s += note(r, "margins");
  }

  s += note(r, "end");

  // ---- figures ----
  if (!r.figures.empty() || !r.diagram_links.empty()) {
    s += "## Figures\n\n";
    // One per row: each figure holds a panel per link and is drawn to be read at its full width.
    for (const auto& f : r.figures) s += "![](" + f + ")\n\n";
    if (!r.diagram_links.empty()) {
      s += "Diagrams: ";
      for (std::size_t k = 0; k < r.diagram_links.size(); ++k)
        s += (k ? ", " : "") + std::string("[") +
             (r.diagram_links[k].second.empty() ? r.diagram_links[k].first : r.diagram_links[k].second) +
             "](" + r.diagram_links[k].first + ")";
      s += ".\n";
    }
  }
  return s;
}

}  // namespace blocksim::tuning
