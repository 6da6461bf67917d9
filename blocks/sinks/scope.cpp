// scope: records its inputs u1…un at every log time; the run writes them as CSV (README, "Scopes").
// The block itself computes nothing: the simulator copies its inputs into the Context's log.
#include "blocks/framework/registry.hpp"

namespace blocksim {

namespace {

class Scope final : public Block {
 public:
  explicit Scope(const Params& p) {
    const int n = p.integer("inputs");
    for (int i = 1; i <= n; ++i) add_input("u" + std::to_string(i), kInherit, /*feedthrough=*/false);
  }
  void outputs(const BlockIo& /*io*/) const override {}
};

}  // namespace

BlockInfo scope_info() {
  BlockInfo info;
  info.type = "scope";
  info.kind = "sinks";
  info.doc =
      "Records its inputs at every log time and writes them as CSV: header t,<label>,…, one row per log "
      "time. Without labels a vector input of width n from block.port is named block.port[0..n-1].";
  info.params = {
      {"file", ParamType::String, "", false, -1e300, 1e300,
       "CSV file, relative to the run's output directory (default <block>.csv)"},
      {"labels", ParamType::StringList, "", false, -1e300, 1e300,
       "column names, one per logged signal element"},
      {"inputs", ParamType::Integer, "1", false, 1, 1000,
       "number of inputs u1…un (default: as many as are wired)"},
  };
  info.inputs = {{"u1…un", "inherited", "signals to record"}};
  info.sample_time = SampleTime::LogTimes;
  info.example = "{file: arm.csv, labels: [q1, q2], inputs: 2}";
  info.inputs_from_wiring = true;
  info.role = BlockRole::Scope;
  info.make = [](const Params& p) { return std::make_unique<Scope>(p); };
  return info;
}

}  // namespace blocksim
