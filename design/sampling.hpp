#pragma once
// Between continuous and sampled linear models by the zero-order hold: the exact discretisation of
// x' = A x + B u with u held over each period T, and its inverse (a continuous equivalent of a sampled
// model, `linearize --continuous`).
#include <Eigen/Dense>

#include "design/linear_model.hpp"

namespace blocksim::design {

// Phi = e^{A T}, Gamma = (integral over [0, T] of e^{A s} ds) B: the exponential of [[A B]; [0 0]] T.
void zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double T, Eigen::MatrixXd& Phi, Eigen::MatrixXd& Gamma);

// The model sampled at m.sample_time by a zero-order hold (C and D unchanged).
LinearModel to_discrete(const LinearModel& m, double T);

// The continuous model whose zero-order hold at m.sample_time is m: [[A B]; [0 0]] = log([[Phi Gamma];
// [0 I]]) / T, the principal matrix logarithm. It exists (and is real) only when no pole of m lies on the
// closed negative real axis of the z-plane (z = 0 among them: a pure delay has no continuous equivalent);
// otherwise an InputError naming the pole.
LinearModel to_continuous(const LinearModel& m);

}  // namespace blocksim::design
