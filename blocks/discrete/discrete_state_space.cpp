// x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], x[0] = x0.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

std::string shape(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

// Discrete state: x (n values), then n more that update() computes A x + B u into before copying it back,
// since the product cannot be formed in place and update() may not allocate or change the block.
class DiscreteStateSpace final : public Block {
 public:
  explicit DiscreteStateSpace(const Params& p)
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
    set_states(0, static_cast<int>(2 * n));
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    if (in[0] != b_.cols()) {
      p.fail_block(p.block_prefix() + "B is " + shape(b_) + " but input u has width " +
                   std::to_string(in[0]));
    }
  }

  void initialize(const BlockIo& io) const override {
    auto z = io.z();
    std::copy(x0_.begin(), x0_.end(), z.begin());
    std::fill(z.begin() + x0_.size(), z.end(), 0.0);
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.vout(0);
    y.noalias() = c_ * state(io);
    if (feedthrough_) y.noalias() += d_ * io.vin(0);  // reads u only with direct feedthrough
  }

  void update(const BlockIo& io) const override {
    const Eigen::Index n = a_.rows();
    Eigen::Map<Eigen::VectorXd> next(io.z().data() + n, n);
    next.noalias() = a_ * state(io);
    next.noalias() += b_ * io.vin(0);
    std::copy(next.begin(), next.end(), io.z().begin());
  }

 private:
  Eigen::Map<const Eigen::VectorXd> state(const BlockIo& io) const { return {io.z().data(), a_.rows()}; }

  Eigen::MatrixXd a_, b_, c_, d_;
  Eigen::VectorXd x0_;
  bool feedthrough_ = false;
};

}  // namespace

BlockInfo discrete_state_space_info() {
  return {.type = "discrete_state_space",
          .doc = R"(Discrete linear state-space model, Simulink's Discrete State-Space: at each hit
              y[k] = C x[k] + D u[k], then x[k+1] = A x[k] + B u[k]; x[0] = x0. With n states, m inputs
              and q outputs: A is n x n, B n x m, C q x n, D q x m (or 0), written as for state_space
              (a column B is [[0], [1]]). Needs a block-level sample_time; direct feedthrough only when
              D has a nonzero entry.)",
          .params = {required_param("A", ParamType::Matrix, "state matrix, n x n"),
                     required_param("B", ParamType::Matrix, "input matrix, n x m"),
                     required_param("C", ParamType::Matrix, "output matrix, q x n"),
                     param("D", ParamType::Matrix, "0", "feedthrough matrix, q x m (0: all zeros)"),
                     param("x0", ParamType::Vector, "0", "initial state (a number: every state)")},
          .sample_time = SampleTime::Discrete,
          .example = "{A: [[1, 0.1], [0, 0.9]], B: [[0], [0.1]], C: [[1, 0]]}",
          .make = factory<DiscreteStateSpace>};
}

}  // namespace blocksim
