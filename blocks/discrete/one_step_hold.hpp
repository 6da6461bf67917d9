#pragma once
// The body unit_delay and memory share: the discrete state z holds the input of the last update(), and
// outputs() gives it. At an update point the simulator calls outputs() (the value held from before) for
// every block and then update() (z takes the input there); what differs is only when update() runs: at
// unit_delay's sample hits, at memory's major steps.
#include <algorithm>
#include <string>

#include "blocks/framework/registry.hpp"
#include "blocks/math/broadcast.hpp"

namespace blocksim {

class OneStepHold : public Block {
 public:
  // `held` says, for the catalogue, which input the output is ("u one sample period ago").
  OneStepHold(const Params& p, const char* what, const char* held) {
    const int n = width_fixed_by(p, {"x0"});
    add_input("u", n, {what, "inherited (or the length of x0)"}, /*feedthrough=*/false);
    add_output("y", n, {held, "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    require_input_width(p, in[0], out[0], "x0 has " + std::to_string(out[0]) + " components");
    x0_ = broadcast(p, "x0", out[0], "the signal width");
    set_states(0, out[0]);
  }

  void initialize(const BlockIo& io) const override { std::copy(x0_.begin(), x0_.end(), io.z().begin()); }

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

}  // namespace blocksim
