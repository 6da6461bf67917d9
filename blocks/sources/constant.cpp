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
  BlockInfo info;
  info.type = "constant";
  info.doc = "Outputs a constant number or vector.";
  info.params = {param("value", ParamType::Vector, "1",
                       "the output: a number or a list (its length is the output width)")};
  info.sample_time = SampleTime::Constant;
  info.example = "{value: [1, 2]}";
  info.make = factory<Constant>;
  return info;
}

}  // namespace blocksim
