// x' = A x + B u, y = C x + D u, x(0) = x0.
#include "blocks/framework/registry.hpp"

#include <algorithm>

#include "blocks/continuous/state_space_matrices.hpp"

namespace blocksim {

namespace {

class StateSpace final : public Block {
 public:
  explicit StateSpace(const Params& p) : m_(p) {
    add_input("u", m_.inputs(), {"input vector", "m (columns of B)"}, m_.feedthrough);
    add_output("y", m_.outputs(), {"output vector", "q (rows of C)"});
    set_states(m_.states(), 0);
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    m_.check_input_width(in[0], p);
  }

  void initialize(const BlockIo& io) const override {
    auto x = io.x_mut();
    std::copy(m_.x0.begin(), m_.x0.end(), x.begin());
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.vout(0);
    y.noalias() = m_.c * io.vx();
    if (m_.feedthrough) y.noalias() += m_.d * io.vin(0);  // reads u only with direct feedthrough
  }

  void derivatives(const BlockIo& io) const override {
    auto xdot = io.vxdot();
    xdot.noalias() = m_.a * io.vx();
    xdot.noalias() += m_.b * io.vin(0);
  }

  bool provides_partials() const override { return true; }
  void partials(const BlockIo& /*io*/, Partials& d) const override {
    d.dy_dx(0) = m_.c;
    d.dy_du(0, 0) = m_.d;
    d.dxdot_dx() = m_.a;
    d.dxdot_du(0) = m_.b;
  }

 private:
  StateSpaceMatrices m_;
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
