// Concatenates its inputs u1…un into one vector.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/port_widths.hpp"

namespace blocksim {

namespace {

class Mux final : public Block {
 public:
  explicit Mux(const Params& p) : widths_(port_widths(p, "inputs")) {
    for (size_t i = 0; i < widths_.size(); ++i)
      add_input(numbered("u", i + 1), widths_[i], {"the pieces", "inherited, or as listed in inputs"});
    add_output("y", kInherit, {"[u1; u2; …; un]", "sum of the input widths"});
  }

  // The output is as wide as all inputs together, known once every input width is.
  void infer_widths(std::span<const int> in, std::span<int> out) const override {
    int total = 0;
    for (size_t i = 0; i < in.size(); ++i) {
      const int w = widths_[i] != kInherit ? widths_[i] : in[i];
      if (w <= 0) return;
      total += w;
    }
    out[0] = total;
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    for (size_t i = 0; i < in.size(); ++i) {
      if (widths_[i] != kInherit && in[i] != widths_[i]) {
        p.fail("inputs", "input u" + std::to_string(i + 1) + " is declared with width " +
                             std::to_string(widths_[i]) + " but has width " + std::to_string(in[i]));
      }
    }
  }

  // A scalar piece (a mux of scalar signals into a state vector: every derivative evaluation of such a
  // diagram runs this) is one assignment; std::copy would call memmove for each.
  void outputs(const BlockIo& io) const override {
    double* y = io.out(0).data();
    for (size_t i = 0; i < widths_.size(); ++i) {
      const auto u = io.in(static_cast<int>(i));
      if (u.size() == 1)
        *y++ = u[0];
      else
        y = std::copy(u.begin(), u.end(), y);
    }
  }

  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    Eigen::Index row = 0;
    for (size_t i = 0; i < widths_.size(); ++i) {
      const auto w = static_cast<Eigen::Index>(io.in(static_cast<int>(i)).size());
      d.dy_du(0, static_cast<int>(i)).middleRows(row, w).setIdentity();
      row += w;
    }
  }

 private:
  std::vector<int> widths_;
};

}  // namespace

BlockInfo mux_info() {
  return {
      .type = "mux",
      .doc = "Concatenates its inputs u1…un, in order, into one vector y.",
      .params = {param("inputs", ParamType::Vector, "2",
                       "number of inputs (widths inherited; left out: the highest uN wired), or a list of "
                       "their widths (-1: inherited)")},
      .sample_time = SampleTime::Inherited,
      .example = "{inputs: 3}",
      .make = factory<Mux>,
      .inputs_from_wiring = true};  // `inputs` left out: as many as the diagram wires
}

}  // namespace blocksim
