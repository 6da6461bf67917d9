// y = min(max(u, lower), upper), elementwise.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "blocks/math/band.hpp"
#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using band::kAbove;
using band::kBelow;

class Saturation final : public Block {
 public:
  explicit Saturation(const Params& p) {
    if (!p.has("lower") && !p.has("upper")) p.fail_block(p.block_prefix() + "give lower, upper or both");
    add_input("u", kInherit, {"signal to limit"});
    add_output("y", kInherit, {"the limited signal", "width of u"});
  }

  // The limits are expanded to the input width here, once it is known.
  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    const int n = in[0];
    lower_ = broadcast_or(p, "lower", n, -kInf, "the input width");
    upper_ = broadcast_or(p, "upper", n, kInf, "the input width");
    band::require_ordered(p, lower_, upper_, "lower", "is above upper");
    set_modes(n);
    set_zero_crossings(std::vector<Crossing>(static_cast<size_t>(2 * n), Crossing::Either));
  }

  // A fixed-step solver does not locate corners, so a held mode would only move each one to the next major
  // step: there every evaluation clamps the input it sees. Only a solver that locates the corners holds the
  // mode between major steps, so that the output is smooth (u itself, or a limit) inside a step and the
  // corner is found by its surface.
  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    const auto u = io.in(0);
    const auto m = io.mode();
    for (size_t i = 0; i < y.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      if (io.major) m[i] = band::piece(u[i], lower_(k), upper_(k));
      if (!io.locates_events || io.major) {
        y[i] = std::clamp(u[i], lower_(k), upper_(k));
      } else {
        y[i] = m[i] == kBelow ? lower_(k) : m[i] == kAbove ? upper_(k) : u[i];
      }
    }
  }

  // 1 inside the band, 0 at a limit: from the held mode where one is held, else from where u is now.
  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    const auto u = io.in(0);
    const auto m = io.mode();
    auto dy = d.dy_du(0, 0);
    for (size_t i = 0; i < u.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const double piece = io.locates_events ? m[i] : band::piece(u[i], lower_(k), upper_(k));
      dy(k, k) = piece == band::kInside ? 1.0 : 0.0;
    }
  }

  // Per component i: g[2i] = u - lower, g[2i+1] = u - upper (an absent limit: a constant 1).
  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    band::surfaces(io.in(0), lower_, upper_, g);
  }

 private:
  Eigen::VectorXd lower_, upper_;
};

}  // namespace

BlockInfo saturation_info() {
  return {.type = "saturation",
          .doc = R"(Limits each component of u to [lower, upper]. A limit that is left out is no limit on
              that side; a single number applies to every component. Zero crossings: u - lower and
              u - upper per component (g[2i], g[2i+1]), so a solver that locates events lands on each
              corner; under it the mode (-1 at lower, 0 between, +1 at upper) is decided at major steps and
              held inside a step. Fixed-step solvers clamp at every evaluation.)",
          .params = {param("lower", ParamType::Vector, "", "lower limit (a number, or one per component)"),
                     param("upper", ParamType::Vector, "", "upper limit (a number, or one per component)")},
          .sample_time = SampleTime::Inherited,
          .example = "{lower: -1, upper: 1}",
          .make = factory<Saturation>};
}

}  // namespace blocksim
