// scope: records its inputs u1…un at every log time; the run writes them as CSV, MAT or HDF5 (README,
// "Scopes"; the compiler reads `format`, `mat_version` and `compression`: scheduler/diagram.cpp).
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
      .doc = R"(Records its inputs at every log time and writes them as CSV (header t,<label>,…, one row
          per log time), a MAT-file (a structure with time: NAME.time, NAME.signals.values,
          NAME.signals.label) or HDF5 (group NAME: t, values with the attribute labels). Without labels a
          vector input of width n from block.port is named block.port[0..n-1].)",
      .params = {param("file", ParamType::String, "",
                       "log file, relative to the run's output directory (default <block>.csv); its extension "
                       "follows a binary format (.mat, .h5)"),
                 param("format", ParamType::String, "csv",
                       "csv, mat (MAT-file) or h5 (HDF5); default csv, or `blocksim run --log-format`"),
                 param("mat_version", ParamType::Real, "7.3",
                       "MAT-file version of format mat: 7.3 (HDF5, appended as the run goes) or 5 (written at "
                       "the end)"),
                 param("compression", ParamType::Integer, "0", "deflate level of format mat and h5 (0: none)")
                     .within(0, 9),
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
