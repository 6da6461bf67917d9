#pragma once
// The shape sum and product share: one operator character per input, from a string parameter ("+-+",
// "*/"); with one operator, one input u reduced over its components (output width 1); with n, inputs u1…un
// and an output as wide as the widest input, inputs of width 1 broadcast to it.
#include <span>
#include <string>

#include "blocks/framework/block.hpp"
#include "blocks/framework/params.hpp"

namespace blocksim {

class ElementwiseBlock : public Block {
 protected:
  // `ops` holds the two operator characters allowed (say "+-"), `what` names one in errors and port docs
  // ("sign"), `result` is the doc of the output ("the signed sum"). Spaces and '|' (a spacer, as in
  // Simulink) are skipped.
  ElementwiseBlock(const Params& p, const std::string& param, const char (&ops)[3], const std::string& what,
                   const std::string& result);

  // Every input of width 1 or the output's (with more than one input).
  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override;

  // The operator characters, one per input.
  const std::string& ops() const { return ops_; }
  bool reduces() const { return ops_.size() == 1; }

 private:
  std::string ops_;
};

}  // namespace blocksim
