// x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], x[0] = x0.
#include "blocks/framework/registry.hpp"

#include <algorithm>

#include "blocks/continuous/state_space_matrices.hpp"

namespace blocksim {

namespace {

// Discrete state: x (n values), then n more that update() computes A x + B u into before copying it back,
// since the product cannot be formed in place and update() may not allocate or change the block.
class DiscreteStateSpace final : public Block {
 public:
  explicit DiscreteStateSpace(const Params& p) : m_(p) {
    add_input("u", m_.inputs(), {"input vector", "m (columns of B)"}, m_.feedthrough);
    add_output("y", m_.outputs(), {"output vector", "q (rows of C)"});
    set_states(0, 2 * m_.states());
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    m_.check_input_width(in[0], p);
  }

  void initialize(const BlockIo& io) const override {
    auto z = io.z();
    std::copy(m_.x0.begin(), m_.x0.end(), z.begin());
    std::fill(z.begin() + m_.x0.size(), z.end(), 0.0);
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.vout(0);
    y.noalias() = m_.c * state(io);
    if (m_.feedthrough) y.noalias() += m_.d * io.vin(0);  // reads u only with direct feedthrough
  }

  void update(const BlockIo& io) const override {
    const Eigen::Index n = m_.states();
    Eigen::Map<Eigen::VectorXd> next(io.z().data() + n, n);
    next.noalias() = m_.a * state(io);
    next.noalias() += m_.b * io.vin(0);
    std::copy(next.begin(), next.end(), io.z().begin());
  }

 private:
  Eigen::Map<const Eigen::VectorXd> state(const BlockIo& io) const { return {io.z().data(), m_.states()}; }

  StateSpaceMatrices m_;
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
