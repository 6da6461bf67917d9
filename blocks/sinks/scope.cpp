// scope: records its inputs u1…un at every log time; the run writes them as CSV (README, "Scopes").
// The block itself computes nothing: the simulator copies its inputs into the Context's log.
#include "blocks/framework/registry.hpp"

namespace blocksim {

namespace {

class Scope final : public Block {
 public:
  explicit Scope(const Params& p) {
    const int n = p.integer("inputs");
    for (int i = 1; i <= n; ++i)
      add_input("u" + std::to_string(i), kInherit, {"signals to record"}, /*feedthrough=*/false);
  }
  void outputs(const BlockIo& /*io*/) const override {}
};

}  // namespace

BlockInfo scope_info() {
  return {
      .type = "scope",
      .doc = R"(Records its inputs at every log time and writes them as CSV: header t,<label>,…, one row
          per log time. Without labels a vector input of width n from block.port is named
          block.port[0..n-1].)",
      .params = {param("file", ParamType::String, "",
                       "CSV file, relative to the run's output directory (default <block>.csv)"),
                 param("labels", ParamType::StringList, "", "column names, one per logged signal element"),
                 param("inputs", ParamType::Integer, "1",
                       "number of inputs u1…un (default: as many as are wired)")
                     .within(1, 1000)},
      .sample_time = SampleTime::LogTimes,
      .example = "{file: arm.csv, labels: [q1, q2], inputs: 2}",
      .make = factory<Scope>,
      .inputs_from_wiring = true,
      .role = BlockRole::Scope};
}

}  // namespace blocksim
