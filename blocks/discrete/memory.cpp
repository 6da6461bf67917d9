// y = u at the previous major step, y = x0 at the first: a one-step delay that breaks algebraic loops.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

// Discrete state z: the input held at the last major step. Without a sample_time the engine calls
// update() at every major step (a block with discrete states and no sample time); with one, at its hits.
class Memory final : public Block {
 public:
  explicit Memory(const Params& p) {
    const int n = width_fixed_by(p, {"x0"});
    add_input("u", n, {"signal to hold (no direct feedthrough)", "inherited (or the length of x0)"},
              /*feedthrough=*/false);
    add_output("y", n, {"u at the previous major step", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    require_input_width(p, in[0], out[0], "x0 has " + std::to_string(out[0]) + " components");
    x0_ = broadcast(p, "x0", out[0], "the signal width");
    set_states(0, out[0]);
  }

  void initialize(const BlockIo& io) const override { std::copy(x0_.begin(), x0_.end(), io.z().begin()); }

  // At a major step the simulator calls outputs() (the value held from the step before) for every block,
  // and then update() (z takes this step's input); solver stages in between see the held value.
  void outputs(const BlockIo& io) const override {
    const auto z = io.z();
    std::copy(z.begin(), z.end(), io.out(0).begin());
  }
  void update(const BlockIo& io) const override {
    const auto u = io.in(0);
    std::copy(u.begin(), u.end(), io.z().begin());
  }

 private:
  Eigen::VectorXd x0_;
};

}  // namespace

BlockInfo memory_info() {
  return {.type = "memory",
          .doc = R"(Memory, as Simulink's: outputs its input from the previous major step, x0 at the first
              (t = 0). No direct feedthrough, so it breaks algebraic loops. "Previous step" is the
              solver's last major step: under euler and rk4 one step dt before (less where a step is cut
              short to land on a sample hit or a breakpoint); under dopri5, bdf and adams the last
              accepted step, whose length the solver chooses from its tolerances (steps also end at log
              times, sample hits, breakpoints and events, each a major step), so the delay varies with
              the step size. The output is constant between major
              steps. With a block-level sample_time it holds the input of the previous hit instead, as
              unit_delay does.)",
          .params = {param("x0", ParamType::Vector, "0", "output until the first major step after t = 0")},
          .sample_time = SampleTime::Inherited,
          .example = "{x0: 0}",
          .make = factory<Memory>};
}

}  // namespace blocksim
