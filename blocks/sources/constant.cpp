// y = value (a number or a vector), at all times.
#include "blocks/framework/registry.hpp"

namespace blocksim {

namespace {

class Constant final : public Block {
 public:
  explicit Constant(const Params& p) : value_(p.vector("value")) {
    if (value_.size() == 0) p.fail("value", "needs at least one number");
    add_output("y", static_cast<int>(value_.size()), {"the constant", "length of value"});
  }
  void outputs(const BlockIo& io) const override { io.vout(0) = value_; }

 private:
  Eigen::VectorXd value_;
};

}  // namespace

BlockInfo constant_info() {
  return {.type = "constant",
          .doc = "Outputs a constant number or vector.",
          .params = {param("value", ParamType::Vector, "1",
                           "the output: a number or a list (its length is the output width)")},
          .sample_time = SampleTime::Constant,
          .example = "{value: [1, 2]}",
          .make = factory<Constant>};
}

}  // namespace blocksim
