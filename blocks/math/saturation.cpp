// y = min(max(u, lower), upper), elementwise.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <limits>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
    for (int i = 0; i < n; ++i) {
      if (lower_(i) > upper_(i)) p.fail("lower", "is above upper");
    }
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    const auto u = io.in(0);
    for (size_t i = 0; i < y.size(); ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      y[i] = std::clamp(u[i], lower_(k), upper_(k));
    }
  }

 private:
  Eigen::VectorXd lower_, upper_;
};

}  // namespace

BlockInfo saturation_info() {
  return {.type = "saturation",
          .doc = R"(Limits each component of u to [lower, upper]. A limit that is left out is no limit on
              that side; a single number applies to every component.)",
          .params = {param("lower", ParamType::Vector, "", "lower limit (a number, or one per component)"),
                     param("upper", ParamType::Vector, "", "upper limit (a number, or one per component)")},
          .sample_time = SampleTime::Inherited,
          .example = "{lower: -1, upper: 1}",
          .make = factory<Saturation>};
}

}  // namespace blocksim
