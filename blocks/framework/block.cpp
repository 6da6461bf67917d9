#include "blocks/framework/block.hpp"

#include <algorithm>

#include "blocks/framework/params.hpp"

namespace blocksim {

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
