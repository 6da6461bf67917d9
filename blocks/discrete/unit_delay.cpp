// y[k] = u[k-1], y[0] = x0: delays its input by one sample period.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

class UnitDelay final : public Block {
 public:
  explicit UnitDelay(const Params& p) {
    const int n = width_fixed_by(p, {"x0"});
    add_input("u", n, {"signal to delay (no direct feedthrough)", "inherited (or the length of x0)"},
              /*feedthrough=*/false);
    add_output("y", n, {"u one sample period ago", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    require_input_width(p, in[0], out[0], "x0 has " + std::to_string(out[0]) + " components");
    x0_ = broadcast(p, "x0", out[0], "the signal width");
    set_states(0, out[0]);
  }

  void initialize(const BlockIo& io) const override { std::copy(x0_.begin(), x0_.end(), io.z().begin()); }

  // At each hit the simulator calls outputs() (the held value z = u[k-1]) and then update() (z = u[k]).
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

BlockInfo unit_delay_info() {
  return {.type = "unit_delay",
          .doc = R"(Unit delay z^-1: at each sample hit k outputs the input of hit k-1 (x0 at the first
              hit). Needs a block-level sample_time; no direct feedthrough, so it breaks algebraic loops.)",
          .params = {param("x0", ParamType::Vector, "0", "output at the first hit")},
          .sample_time = SampleTime::Discrete,
          .example = "{x0: 0}",
          .make = factory<UnitDelay>};
}

}  // namespace blocksim
