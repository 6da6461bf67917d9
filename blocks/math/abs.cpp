// y = |u|, elementwise.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>

namespace blocksim {

namespace {

class Abs final : public Block {
 public:
  explicit Abs(const Params& /*p*/) {
    add_input("u", kInherit, {"input signal"});
    add_output("y", kInherit, {"|u|", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& /*p*/) override {
    set_modes(in[0]);
    set_zero_crossings(std::vector<Crossing>(static_cast<size_t>(in[0]), Crossing::Either));
  }

  // Mode per component: +1 where u >= 0 at the last major step, -1 below. Only a solver that locates the
  // corner holds it inside a step (y = mode * u, which may dip below zero past the corner until the solver
  // lands on it); fixed-step solvers, which do not locate it, take |u| at every evaluation.
  void outputs(const BlockIo& io) const override {
    const auto m = io.mode();
    const auto u = io.in(0);
    if (io.major) {
      for (size_t i = 0; i < u.size(); ++i) m[i] = u[i] >= 0 ? 1.0 : -1.0;
    }
    if (!io.locates_events || io.major) {
      io.vout(0) = io.vin(0).cwiseAbs();
      return;
    }
    auto y = io.out(0);
    for (size_t i = 0; i < u.size(); ++i) y[i] = m[i] * u[i];
  }

  // The held sign where one is held, else the sign outputs() takes now.
  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    const auto m = io.mode();
    const auto u = io.in(0);
    auto dy = d.dy_du(0, 0);
    for (size_t i = 0; i < u.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      dy(k, k) = io.locates_events ? m[i] : (u[i] >= 0 ? 1.0 : -1.0);
    }
  }

  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    const auto u = io.in(0);
    std::copy(u.begin(), u.end(), g.begin());
  }
};

}  // namespace

BlockInfo abs_info() {
  return {.type = "abs",
          .doc = R"(Absolute value of each component. Zero crossing: u per component, so a solver that locates
              events lands on each corner; under it the sign of u is decided at major steps and held inside
              a step. Fixed-step solvers take |u| at every evaluation.)",
          .sample_time = SampleTime::Inherited,
          .example = "{}",
          .make = factory<Abs>};
}

}  // namespace blocksim
