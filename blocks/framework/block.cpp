#include "blocks/framework/block.hpp"

#include <algorithm>

#include "blocks/framework/params.hpp"

namespace blocksim {

Partials::Partials(std::span<const int> out_w, std::span<const int> in_w, int nx)
    : out_w_(out_w.begin(), out_w.end()), in_w_(in_w.begin(), in_w.end()), nx_(nx) {
  size_t total = 0;
  const auto add = [&](int rows, int cols) {
    begin_.push_back(total);
    total += static_cast<size_t>(rows) * static_cast<size_t>(cols);
  };
  for (int wo : out_w_) add(wo, nx_);
  for (int wo : out_w_) {
    for (int wi : in_w_) add(wo, wi);
  }
  add(nx_, nx_);
  for (int wi : in_w_) add(nx_, wi);
  data_.assign(total, 0.0);
}

void Block::infer_widths(std::span<const int> in, std::span<int> out) const {
  int widest = 0;
  for (int w : in) widest = std::max(widest, w);
  for (size_t i = 0; i < out.size(); ++i) {
    out[i] = outputs_[i].width != kInherit ? outputs_[i].width : std::max(out[i], widest);
  }
}

void Block::finalize(std::span<int> /*in*/, std::span<const int> /*out*/, const Params& /*p*/) {}

void Block::initialize(const BlockIo& io) const {
  for (double& v : io.x_mut()) v = 0;
  for (double& v : io.z()) v = 0;
}

}  // namespace blocksim
