// x' = A x + B u, y = C x + D u, x(0) = x0.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

class StateSpace final : public Block {
 public:
  explicit StateSpace(const Params& p)
      : a_(p.matrix("A")), b_(p.matrix("B")), c_(p.matrix("C")), d_(p.matrix("D")) {
    const Eigen::Index n = a_.rows();
    if (n == 0 || a_.cols() != n) p.fail("A", "must be square, got " + shape(a_));
    if (b_.rows() != n) {
      p.fail("B", "must have " + std::to_string(n) + " rows (one per state), got " + shape(b_) +
                      (b_.rows() == 1 && b_.cols() == n ? " (write a column as [[b1], [b2], …])" : ""));
    }
    if (c_.cols() != n)
      p.fail("C", "must have " + std::to_string(n) + " columns (one per state), got " + shape(c_));
    const Eigen::Index m = b_.cols(), q = c_.rows();
    // D = 0 (the default) stands for the zero matrix of the right size.
    if (d_.size() == 1 && d_(0, 0) == 0) d_ = Eigen::MatrixXd::Zero(q, m);
    if (d_.rows() != q || d_.cols() != m) {
      p.fail("D", "must be " + std::to_string(q) + "x" + std::to_string(m) +
                      " (rows of C x columns of B), got " + shape(d_));
    }
    x0_ = broadcast(p, "x0", static_cast<int>(n), "the number of states");
    feedthrough_ = (d_.array() != 0).any();
    add_input("u", static_cast<int>(m), {"input vector", "m (columns of B)"}, feedthrough_);
    add_output("y", static_cast<int>(q), {"output vector", "q (rows of C)"});
    set_states(static_cast<int>(n), 0);
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    if (in[0] != b_.cols()) {
      p.fail_block(p.block_prefix() + "B is " + shape(b_) + " but input u has width " +
                   std::to_string(in[0]));
    }
  }

  void initialize(const BlockIo& io) const override {
    auto x = io.x_mut();
    std::copy(x0_.begin(), x0_.end(), x.begin());
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.vout(0);
    y.noalias() = c_ * io.vx();
    if (feedthrough_) y.noalias() += d_ * io.vin(0);  // reads u only with direct feedthrough
  }

  void derivatives(const BlockIo& io) const override {
    auto xdot = io.vxdot();
    xdot.noalias() = a_ * io.vx();
    xdot.noalias() += b_ * io.vin(0);
  }

  bool provides_partials() const override { return true; }
  void partials(const BlockIo& /*io*/, Partials& d) const override {
    d.dy_dx(0) = c_;
    d.dy_du(0, 0) = d_;
    d.dxdot_dx() = a_;
    d.dxdot_du(0) = b_;
  }

 private:
  Eigen::MatrixXd a_, b_, c_, d_;
  Eigen::VectorXd x0_;
  bool feedthrough_ = false;
};

}  // namespace

BlockInfo state_space_info() {
  return {.type = "state_space",
          .doc = R"(Linear state-space model dx/dt = A x + B u, y = C x + D u, x(0) = x0. With n states, m
              inputs and q outputs: A is n x n, B n x m, C q x n, D q x m (or 0). Matrices are lists of
              rows: a plain list is one row, so a column B is written [[0], [1]]. Direct feedthrough only
              when D has a nonzero entry.)",
          .params = {required_param("A", ParamType::Matrix, "state matrix, n x n"),
                     required_param("B", ParamType::Matrix, "input matrix, n x m"),
                     required_param("C", ParamType::Matrix, "output matrix, q x n"),
                     param("D", ParamType::Matrix, "0", "feedthrough matrix, q x m (0: all zeros)"),
                     param("x0", ParamType::Vector, "0", "initial state (a number: every state)")},
          .sample_time = SampleTime::Continuous,
          .example = "{A: [[0, 1], [-2, -0.5]], B: [[0], [1]], C: [[1, 0]]}",
          .make = factory<StateSpace>};
}

}  // namespace blocksim
