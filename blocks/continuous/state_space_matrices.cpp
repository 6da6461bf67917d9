#include "blocks/continuous/state_space_matrices.hpp"

#include <string>

#include "blocks/framework/params.hpp"
#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

}  // namespace

StateSpaceMatrices::StateSpaceMatrices(const Params& p)
    : a(p.matrix("A")), b(p.matrix("B")), c(p.matrix("C")), d(p.matrix("D")) {
  const Eigen::Index n = a.rows();
  if (n == 0 || a.cols() != n) p.fail("A", "must be square, got " + shape(a));
  if (b.rows() != n) {
    p.fail("B", "must have " + std::to_string(n) + " rows (one per state), got " + shape(b) +
                    (b.rows() == 1 && b.cols() == n ? " (write a column as [[b1], [b2], …])" : ""));
  }
  if (c.cols() != n) p.fail("C", "must have " + std::to_string(n) + " columns (one per state), got " + shape(c));
  const Eigen::Index m = b.cols(), q = c.rows();
  // D = 0 (the default) stands for the zero matrix of the right size.
  if (d.size() == 1 && d(0, 0) == 0) d = Eigen::MatrixXd::Zero(q, m);
  if (d.rows() != q || d.cols() != m) {
    p.fail("D", "must be " + std::to_string(q) + "x" + std::to_string(m) + " (rows of C x columns of B), got " +
                    shape(d));
  }
  x0 = broadcast(p, "x0", static_cast<int>(n), "the number of states");
  feedthrough = (d.array() != 0).any();
}

void StateSpaceMatrices::check_input_width(int width, const Params& p) const {
  if (width != b.cols())
    p.fail_block(p.block_prefix() + "B is " + shape(b) + " but input u has width " + std::to_string(width));
}

}  // namespace blocksim
