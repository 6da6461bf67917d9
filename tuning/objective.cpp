#include "tuning/objective.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/reversals.hpp"
#include "analysis/step_metrics.hpp"
#include "util/number_format.hpp"

namespace blocksim::tuning {

namespace {

// Copies column `col` of a row-major log into `out` (capacity kept between runs).
void extract(const ScopeLog& log, int col, std::vector<double>& out) {
  const std::size_t rows = log.rows();
  out.resize(rows);
  for (std::size_t r = 0; r < rows; ++r) out[r] = log.at(r, col);
}

std::string scope_names(const Context& ctx) {
  std::string s;
  for (const auto& l : ctx.logs()) s += (s.empty() ? "" : ", ") + ctx.diagram().block(l.block).name;
  return s.empty() ? "(none)" : s;
}

int find_column(const ScopeLog& log, const std::string& label, const std::string& scope,
                const SourceLoc& loc) {
  const int c = log.column(label);
  if (c > 0) return c;
  InputError err(loc, "scope '" + scope + "' has no column '" + label + "'");
  const std::string guess = closest_match(label, log.labels);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  std::string all;
  for (const auto& l : log.labels) all += (all.empty() ? "" : ", ") + l;
  err.add_note("its columns are: " + all);
  throw err;
}

}  // namespace

CompiledObjective::CompiledObjective(const Spec& spec, const Context& probe) {
  const auto& logs = probe.logs();
  for (const Term& t : spec.terms) {
    Resolved r;
    r.spec = &t;
    const ScopeLog* log = probe.log(t.scope);
    if (!log) {
      InputError err(t.scope_loc, "diagram '" + probe.diagram().name() + "' has no scope '" + t.scope + "'");
      std::vector<std::string> names;
      for (const auto& l : logs) {
        names.push_back(probe.diagram().block(l.block).name);
        names.push_back(std::filesystem::path(l.file).stem().string());
      }
      const std::string guess = closest_match(t.scope, names);
      if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
      err.add_note("its scopes are: " + scope_names(probe));
      throw err;
    }
    r.log = static_cast<std::size_t>(log - logs.data());
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
      Column c;
      c.y = find_column(*log, t.columns[i], t.scope, t.column_locs[i]);
      if (i < t.refs.size()) {
        const Reference& ref = t.refs[i];
        if (ref.is_column)
          c.ref_column = find_column(*log, ref.column, t.scope, ref.loc);
        else
          c.ref_value = ref.value;
      }
      r.columns.push_back(c);
    }
    terms_.push_back(std::move(r));
  }
  has_bound_ = !terms_.empty();
  bool any_mse = false;
  for (const Resolved& r : terms_) {
    if (!(r.spec->weight >= 0)) has_bound_ = false;
    any_mse = any_mse || r.spec->metric == Metric::mse;
  }
  has_bound_ = has_bound_ && any_mse;
}

std::vector<int> CompiledObjective::scopes() const {
  std::vector<int> out;
  for (const Resolved& r : terms_) {
    if (std::find(out.begin(), out.end(), static_cast<int>(r.log)) == out.end())
      out.push_back(static_cast<int>(r.log));
  }
  return out;
}

CompiledObjective::Partial CompiledObjective::make_partial() const {
  std::size_t columns = 0;
  for (const Resolved& r : terms_) columns += r.columns.size();
  Partial p;
  p.sums.assign(columns, 0.0);
  return p;
}

void CompiledObjective::partial_terms(const Context& ctx, std::size_t total_rows, Partial& p,
                                      std::span<double> values) const {
  const auto& logs = ctx.logs();
  std::size_t rows = p.rows, slot = 0;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const Resolved& r = terms_[k];
    if (r.spec->metric != Metric::mse) {
      values[k] = 0.0;
      slot += r.columns.size();
      continue;
    }
    const ScopeLog& log = logs[r.log];
    rows = log.rows();
    const double n = static_cast<double>(std::max(total_rows, rows));
    double sum = 0;
    for (const Column& c : r.columns) {
      double& s = p.sums[slot++];
      for (std::size_t i = p.rows; i < rows; ++i) {
        const double ref = c.ref_column > 0 ? log.at(i, c.ref_column) : c.ref_value;
        const double y = log.at(i, c.y);
        s += (ref - y) * (ref - y);  // as analysis::mean_square_error adds them
      }
      sum += s / n;
    }
    values[k] = sum / static_cast<double>(r.columns.size());
  }
  p.rows = rows;
}

double CompiledObjective::column_metric(const Resolved& r, const Column& c, const ScopeLog& log,
                                        ObjectiveWorkspace& w) const {
  const Term& t = *r.spec;
  extract(log, c.y, w.y);
  if (w.y.size() < 2) return std::nan("");  // a run of zero length measures nothing
  if (t.metric == Metric::reversals) return analysis::reversals_per_s(w.t, w.y, t.threshold);
  if (t.metric == Metric::rms) return analysis::root_mean_square(w.y);
  if (!needs_reference(t.metric)) {
    const analysis::TorqueMetrics m = analysis::torque_metrics(w.t, w.y, {t.cutoff_hz}, w.torque);
    if (t.metric == Metric::peak) return m.peak_abs;
    if (t.metric == Metric::chattering) return m.hf_power_share;
    return m.total_variation_per_s;
  }
  if (c.ref_column > 0) {
    extract(log, c.ref_column, w.ref);
  } else {
    w.ref.assign(w.y.size(), c.ref_value);
  }
  if (t.metric == Metric::mse) return analysis::mean_square_error(w.y, w.ref);
  analysis::StepOptions opt;
  opt.band = t.band;
  const analysis::StepMetrics m = analysis::step_metrics(w.t, w.y, w.ref, opt);
  switch (t.metric) {
    case Metric::iae:
      return m.iae;
    case Metric::ise:
      return m.ise;
    case Metric::itae:
      return m.itae;
    case Metric::overshoot:
      return m.overshoot_pct;
    case Metric::rise_time:
      return m.rise_time;
    case Metric::settling_time:
      return m.settling_time;
    case Metric::steady_state_error:
      return m.steady_state_error;
    case Metric::final_error:
      return m.final_error;
    default:
      return m.mse;
  }
}

std::string CompiledObjective::compute(const Context& ctx, ObjectiveWorkspace& work,
                                       std::span<double> values) const {
  std::string problem;
  const auto& logs = ctx.logs();
  std::size_t t_log = static_cast<std::size_t>(-1);
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    const Resolved& r = terms_[k];
    const ScopeLog& log = logs[r.log];
    if (r.log != t_log) {
      extract(log, 0, work.t);
      t_log = r.log;
    }
    double sum = 0;
    for (const Column& c : r.columns) {
      const double v = column_metric(r, c, log, work);
      if (!std::isfinite(v) && problem.empty())
        problem = std::string(to_string(r.spec->metric)) + " of " + r.spec->scope + "." +
                  log.labels[static_cast<std::size_t>(c.y - 1)] + " is " + format_number(v) +
                  (r.spec->metric == Metric::rise_time       ? " (never reached 90 % of the step)"
                   : r.spec->metric == Metric::settling_time ? " (not settled by the end)"
                                                             : "");
      sum += v;
    }
    values[k] = sum / static_cast<double>(r.columns.size());
  }
  return problem;
}

double CompiledObjective::weighted_sum(std::span<const double> values) const {
  double s = 0;
  for (std::size_t k = 0; k < terms_.size(); ++k) s += terms_[k].spec->weight * values[k];
  return s;
}

}  // namespace blocksim::tuning
