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
  BlockInfo info;
  info.type = "scope";
  info.doc =
      "Records its inputs at every log time and writes them as CSV: header t,<label>,…, one row per log "
      "time. Without labels a vector input of width n from block.port is named block.port[0..n-1].";
  info.params = {
      param("file", ParamType::String, "",
            "CSV file, relative to the run's output directory (default <block>.csv)"),
      param("labels", ParamType::StringList, "", "column names, one per logged signal element"),
      param("inputs", ParamType::Integer, "1", "number of inputs u1…un (default: as many as are wired)")
          .within(1, 1000),
  };
  info.sample_time = SampleTime::LogTimes;
  info.example = "{file: arm.csv, labels: [q1, q2], inputs: 2}";
  info.inputs_from_wiring = true;
  info.role = BlockRole::Scope;
  info.make = factory<Scope>;
  return info;
}

}  // namespace blocksim
