#pragma once
// The A, B, C, D, x0 of a linear state-space model as state_space and discrete_state_space take them: read
// from the block's parameters and checked against one another, with errors at the parameter to change.
#include <Eigen/Dense>

namespace blocksim {

class Params;

struct StateSpaceMatrices {
  Eigen::MatrixXd a, b, c, d;  // n x n, n x m, q x n, q x m (a D of 0 is expanded to zeros)
  Eigen::VectorXd x0;          // n
  bool feedthrough = false;    // D has a nonzero entry: y reads u directly

  explicit StateSpaceMatrices(const Params& p);
  int states() const { return static_cast<int>(a.rows()); }
  int inputs() const { return static_cast<int>(b.cols()); }
  int outputs() const { return static_cast<int>(c.rows()); }
  // At finalize(): the wired input's width must be the columns of B.
  void check_input_width(int width, const Params& p) const;
};

}  // namespace blocksim
