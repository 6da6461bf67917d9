#pragma once
// The objective of a tune spec, resolved against a diagram's scopes once (scope and column names become
// indices) and then computed from a finished run's in-memory logs, many times, without files.
//
// Semantics: a term's value is the mean over its columns of the metric of each column (against that column's
// reference); a scenario's objective is sum(weight * term); the evaluator averages over scenarios. A metric
// that is undefined on a run (rise time never reached, not settled, a zero step) is reported as such: the
// tuner counts that evaluation as failed (penalty), the sweep writes "nan".
#include <span>
#include <string>
#include <vector>

#include "analysis/torque_metrics.hpp"
#include "scheduler/context.hpp"
#include "tuning/spec.hpp"

namespace blocksim::tuning {

// Scratch buffers of one worker: after the first evaluation, computing the objective allocates nothing.
struct ObjectiveWorkspace {
  std::vector<double> t, y, ref;
  analysis::TorqueWorkspace torque;
};

class CompiledObjective {
 public:
  // Resolves every term against the scopes of `probe` (any Context of the diagram: scope labels do not depend
  // on parameters). Throws InputError at the spec's term for an unknown scope or column, with "did you mean".
  CompiledObjective(const Spec& spec, const Context& probe);

  std::size_t size() const { return terms_.size(); }
  // The scope logs the terms read (indices into Context::logs()): the only ones a tuning run records.
  std::vector<int> scopes() const;
  const Term& term(std::size_t k) const { return *terms_[k].spec; }

  // The value of every term on the run held by `ctx` (values.size() == size()). Returns "" when all are
  // finite, else a message naming the first undefined one ("rise_time of joints.q1 is nan").
  std::string compute(const Context& ctx, ObjectiveWorkspace& work, std::span<double> values) const;

  // sum(weight * value).
  double weighted_sum(std::span<const double> values) const;

  // Early stopping. While a run goes on, partial_terms() gives per term a lower bound of the value compute()
  // will give at its end: an mse term the squared errors of the rows so far over the rows of a whole run, any
  // other term 0 (every metric is >= 0). Both are exact bounds in floating point too: the sums add the same
  // non-negative numbers in the same order, and dividing by at least as many rows only makes them smaller.
  // Usable (has_lower_bound) when no weight is negative and some term is an mse.
  bool has_lower_bound() const { return has_bound_; }
  struct Partial {
    std::vector<double> sums;  // per term and column, in order: sum of squared errors so far
    std::size_t rows = 0;      // rows of the logs already added to `sums`
    void reset() { std::fill(sums.begin(), sums.end(), 0.0), rows = 0; }
  };
  Partial make_partial() const;
  // Adds the rows logged since the last call and writes the per-term bounds into `values`.
  void partial_terms(const Context& ctx, std::size_t total_rows, Partial& p, std::span<double> values) const;

 private:
  struct Column {
    int y = 0;            // column in the scope log (1-based, 0 is t)
    int ref_column = -1;  // reference column, or -1 for the constant
    double ref_value = 0;
  };
  struct Resolved {
    const Term* spec = nullptr;
    std::size_t log = 0;  // index into Context::logs()
    std::vector<Column> columns;
  };
  double column_metric(const Resolved& r, const Column& c, const ScopeLog& log, ObjectiveWorkspace& w) const;

  std::vector<Resolved> terms_;
  bool has_bound_ = false;
};

}  // namespace blocksim::tuning
