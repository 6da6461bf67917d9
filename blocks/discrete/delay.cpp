// y[k] = u[k-N], y[k] = x0 for k < N: delays its input by N sample periods.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cstddef>
#include <string>

#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

// A delay line longer than this is almost surely a unit mistake (a delay in s written as samples) and would
// make the Context itself a memory problem.
constexpr double kMaxStored = 1e7;

// Discrete state: N slots of n values (a ring buffer, oldest first from `head`), then the head index. The
// index is a double in z so that a reset Context (initialize()) also restarts the ring, and it is exact:
// it never exceeds N - 1 < 2^53.
class Delay final : public Block {
 public:
  explicit Delay(const Params& p) : samples_(p.integer("samples")) {
    if (samples_ < 1) p.fail("samples", "must be at least 1");
    const int n = width_fixed_by(p, {"x0"});
    add_input("u", n, {"signal to delay (no direct feedthrough)", "inherited (or the length of x0)"},
              /*feedthrough=*/false);
    add_output("y", n, {"u N sample periods ago", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    require_input_width(p, in[0], out[0], "x0 has " + std::to_string(out[0]) + " components");
    width_ = out[0];
    if (static_cast<double>(samples_) * width_ > kMaxStored) {
      p.fail("samples", "times the signal width is more than 1e7 stored values");
    }
    x0_ = broadcast(p, "x0", width_, "the signal width");
    set_states(0, samples_ * width_ + 1);
  }

  void initialize(const BlockIo& io) const override {
    auto z = io.z();
    for (int s = 0; s < samples_; ++s) std::copy(x0_.begin(), x0_.end(), z.begin() + s * width_);
    z[z.size() - 1] = 0;  // head
  }

  // At each hit the simulator calls outputs() (the slot at head: u[k-N]) and then update() (that slot
  // takes u[k], and head moves on to the next oldest).
  void outputs(const BlockIo& io) const override {
    const auto z = io.z();
    const auto head = static_cast<std::ptrdiff_t>(z[z.size() - 1]) * width_;
    std::copy(z.begin() + head, z.begin() + head + width_, io.out(0).begin());
  }
  void update(const BlockIo& io) const override {
    auto z = io.z();
    const auto u = io.in(0);
    const int head = static_cast<int>(z[z.size() - 1]);
    std::copy(u.begin(), u.end(), z.begin() + static_cast<std::ptrdiff_t>(head) * width_);
    z[z.size() - 1] = head + 1 == samples_ ? 0 : head + 1;
  }

 private:
  int samples_;
  int width_ = 0;
  Eigen::VectorXd x0_;
};

}  // namespace

BlockInfo delay_info() {
  return {.type = "delay",
          .doc = R"(N-sample delay z^-N: at each sample hit k outputs the input of hit k-N (x0 at the first
              N hits), as Simulink's Delay block with a fixed length. samples: 1 is unit_delay. Needs a
              block-level sample_time; no direct feedthrough, so it breaks algebraic loops. The N past
              inputs are a ring buffer in the discrete state (N times the signal width values).)",
          .params = {param("samples", ParamType::Integer, "1", "delay length N in sample periods (>= 1)")
                         .at_least(1),
                     param("x0", ParamType::Vector, "0", "output at the first N hits")},
          .sample_time = SampleTime::Discrete,
          .example = "{samples: 3, x0: 0}",
          .make = factory<Delay>};
}

}  // namespace blocksim
