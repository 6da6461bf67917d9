// Splits its input into consecutive pieces y1…yn.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <string>

#include "blocks/math/port_widths.hpp"

namespace blocksim {

namespace {

class Demux final : public Block {
 public:
  explicit Demux(const Params& p) : widths_(port_widths(p, "outputs")) {
    // A count splits equally; in a list at most one width may be inherited (it takes what is left).
    count_mode_ = std::all_of(widths_.begin(), widths_.end(), [](int w) { return w == kInherit; });
    if (!count_mode_ && std::count(widths_.begin(), widths_.end(), kInherit) > 1) {
      p.fail("outputs", "at most one width in the list may be -1 (inherited)");
    }
    add_input("u", kInherit, {"the vector to split"});
    for (size_t i = 0; i < widths_.size(); ++i)
      add_output(numbered("y", i + 1), widths_[i],
                 {"the pieces, in order", "width(u)/n, or as listed in outputs"});
  }

  void infer_widths(std::span<const int> in, std::span<int> out) const override {
    const int n = static_cast<int>(widths_.size());
    if (count_mode_) {
      if (in[0] > 0 && in[0] % n == 0) std::fill(out.begin(), out.end(), in[0] / n);
      return;
    }
    int fixed = 0;
    for (int w : widths_) fixed += w;  // kInherit is 0
    for (size_t i = 0; i < out.size(); ++i) {
      if (widths_[i] != kInherit) {
        out[i] = widths_[i];
      } else if (in[0] > fixed) {
        out[i] = in[0] - fixed;
      }
    }
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    const int n = static_cast<int>(widths_.size());
    const std::string head = p.block_prefix() + "input u has width " + std::to_string(in[0]);
    if (count_mode_) {
      if (in[0] % n != 0) {
        p.fail_block(head + ", which cannot be split into " + std::to_string(n) + " equal outputs");
      }
      return;
    }
    int fixed = 0;
    for (int w : widths_) fixed += w;  // kInherit is 0
    const bool has_rest = std::count(widths_.begin(), widths_.end(), kInherit) == 1;
    if (has_rest && in[0] <= fixed) {
      p.fail_block(head + " but the listed widths already need " + std::to_string(fixed) +
                   ", leaving nothing for the -1 output");
    }
    if (!has_rest && in[0] != fixed) {
      p.fail_block(head + " but the listed output widths add up to " + std::to_string(fixed));
    }
  }

  void outputs(const BlockIo& io) const override {
    const double* u = io.in(0).data();
    for (size_t i = 0; i < widths_.size(); ++i) {
      const auto y = io.out(static_cast<int>(i));
      std::copy(u, u + y.size(), y.begin());
      u += y.size();
    }
  }

  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override {
    Eigen::Index col = 0;
    for (size_t i = 0; i < widths_.size(); ++i) {
      const auto w = static_cast<Eigen::Index>(io.out(static_cast<int>(i)).size());
      d.dy_du(static_cast<int>(i), 0).middleCols(col, w).setIdentity();
      col += w;
    }
  }

 private:
  std::vector<int> widths_;
  bool count_mode_ = true;
};

}  // namespace

BlockInfo demux_info() {
  return {.type = "demux",
          .doc = R"(Splits its input u into consecutive pieces y1…yn: a count splits it into equal parts; a
              list gives each output's width (one may be -1: whatever is left).)",
          .params = {param("outputs", ParamType::Vector, "2",
                           "number of equal outputs, or a list of their widths (at most one -1: the rest)")},
          .sample_time = SampleTime::Inherited,
          .example = "{outputs: 3}",
          .make = factory<Demux>};
}

}  // namespace blocksim
