// switch: u1 where u2 meets the criterion, else u3 (Simulink's Switch).
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/broadcast.hpp"
#include "blocks/math/port_widths.hpp"
#include "util/input_error.hpp"

namespace blocksim {

namespace {

enum class Criterion { AtLeast, Above, NonZero };

// Modes, one per component of u2: the input that passes.
constexpr double kU1 = 1, kU3 = 3;

Criterion parse_criteria(const Params& p) {
  std::string c = p.string("criteria");
  c.erase(std::remove(c.begin(), c.end(), ' '), c.end());
  if (c == "u2>=threshold") return Criterion::AtLeast;
  if (c == "u2>threshold") return Criterion::Above;
  if (c == "u2~=0" || c == "u2!=0") return Criterion::NonZero;
  InputError err(p.loc("criteria"), "block '" + p.block_name() +
                                        "', parameter 'criteria': unknown criteria '" + p.string("criteria") +
                                        "' (use 'u2>=threshold', 'u2>threshold' or 'u2~=0')");
  const std::string guess = closest_match(c, {"u2>=threshold", "u2>threshold", "u2~=0", "u2!=0"});
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  throw err;
}

class Switch final : public Block {
 public:
  explicit Switch(const Params& p) : criterion_(parse_criteria(p)) {
    add_input("u1", kInherit, {"passed where u2 meets the criterion", "inherited (the output's, or 1)"});
    add_input("u2", kInherit, {"control input, tested against threshold", "inherited (the output's, or 1)"});
    add_input("u3", kInherit,
              {"passed where u2 does not meet the criterion", "inherited (the output's, or 1)"});
    add_output("y", kInherit, {"u1 or u3, per component", "widest input"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    require_width_or_one(in, out[0], p);
    const int n2 = in[1];
    threshold_ = broadcast(p, "threshold", n2, "the width of u2");
    set_modes(n2);
    set_zero_crossings(std::vector<Crossing>(static_cast<size_t>(n2), Crossing::Either));
  }

  void initialize(const BlockIo& io) const override {
    const auto m = io.mode();
    std::fill(m.begin(), m.end(), kU3);
  }

  // Which input passes is decided at major steps and held inside a step, so y is u1 or u3 throughout a
  // solver step and the engine can locate where u2 reaches the threshold.
  void outputs(const BlockIo& io) const override {
    const auto u1 = io.in(0), u2 = io.in(1), u3 = io.in(2);
    const auto m = io.mode();
    if (io.major) {
      for (size_t j = 0; j < u2.size(); ++j)
        m[j] = passes(u2[j], threshold_(static_cast<Eigen::Index>(j))) ? kU1 : kU3;
    }
    auto y = io.out(0);
    for (size_t i = 0; i < y.size(); ++i) {
      const bool first = m[u2.size() == 1 ? 0 : i] == kU1;
      y[i] = first ? u1[u1.size() == 1 ? 0 : i] : u3[u3.size() == 1 ? 0 : i];
    }
  }

  // The input that passes, by the held mode: 1 from it, 0 from the others (u2 only picks).
  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    const auto u1 = io.in(0), u2 = io.in(1), u3 = io.in(2);
    const auto m = io.mode();
    auto d1 = d.dy_du(0, 0), d3 = d.dy_du(0, 2);
    for (size_t i = 0; i < io.out(0).size(); ++i) {
      const bool first = m[u2.size() == 1 ? 0 : i] == kU1;
      const auto row = static_cast<Eigen::Index>(i);
      if (first) {
        d1(row, u1.size() == 1 ? 0 : row) = 1;
      } else {
        d3(row, u3.size() == 1 ? 0 : row) = 1;
      }
    }
  }

  // u2 - threshold per component of u2 (u2 itself for u2~=0).
  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    const auto u2 = io.in(1);
    for (size_t j = 0; j < u2.size(); ++j) {
      g[j] = criterion_ == Criterion::NonZero ? u2[j] : u2[j] - threshold_(static_cast<Eigen::Index>(j));
    }
  }

 private:
  bool passes(double u2, double threshold) const {
    switch (criterion_) {
      case Criterion::AtLeast:
        return u2 >= threshold;
      case Criterion::Above:
        return u2 > threshold;
      case Criterion::NonZero:
        return u2 != 0;
    }
    return false;
  }

  Criterion criterion_;
  Eigen::VectorXd threshold_;
};

}  // namespace

BlockInfo switch_info() {
  return {.type = "switch",
          .doc = R"(Switch (Simulink's Switch): y = u1 where the control input u2 meets the criterion, else
              u3, per component; inputs of width 1 are broadcast to the widest. criteria is one of
              'u2>=threshold' (the default), 'u2>threshold' or 'u2~=0' (also 'u2!=0'; spaces are ignored,
              and YAML needs no quotes around them). Which input
              passes (mode 1 or 3, one per component of u2) is decided at major steps and held inside a
              solver step. Zero crossing per component of u2: u2 - threshold (u2 for u2~=0), so a solver
              that locates events lands on each switch.)",
          .params = {param("criteria", ParamType::String, "'u2>=threshold'",
                           "'u2>=threshold', 'u2>threshold' or 'u2~=0'"),
                     param("threshold", ParamType::Vector, "0",
                           "threshold u2 is compared with (a number, or one per component of u2)")},
          .sample_time = SampleTime::Inherited,
          .example = "{criteria: 'u2>threshold', threshold: 0.5}",
          .make = factory<Switch>};
}

}  // namespace blocksim
