#pragma once
// The derivative of a vector function in each element of one of its arguments, by central differences: the
// one scheme every linearisation without exact partials uses (the continuous diagram, a sampled loop's hit
// and its flow).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace blocksim::design {

// Column j of `out` is d g / d arg[j] ≈ (g(arg[j] + h) − g(arg[j] − h)) / 2h, h = step · max(1, |arg[j]|)
// (a relative step for large values, an absolute one near zero), for the first out.cols() elements of `arg`.
// `eval(value)` writes g at the current `arg` (which it reads by reference) into `value`; `arg` is left as
// it was.
template <class Eval>
void central_differences(Eigen::VectorXd& arg, double step, Eigen::MatrixXd& out, Eval&& eval) {
  Eigen::VectorXd plus, minus;
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    const double at = arg[j], h = step * std::max(1.0, std::abs(at));
    arg[j] = at + h;
    eval(plus);
    arg[j] = at - h;
    eval(minus);
    arg[j] = at;
    out.col(j) = (plus - minus) / (2 * h);
  }
}

}  // namespace blocksim::design
