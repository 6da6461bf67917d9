// libFuzzer target: a parameter file (`--params FILE` of `blocksim run`, `validate` and `sweep`: a YAML map
// of NAME: VALUE, e.g. a tuner's best.yaml) from arbitrary bytes, read by ParameterSet::from_file and applied
// the way the commands apply it (cli_common.cpp overrides_of, then Diagram::load with the set, check_solver
// and a Context), so that values of the wrong type or shape reach the blocks that use them. Two diagrams: the
// fixture pd_mass.yaml (diagram parameters kp, kd, m; scalar gains) and puma560/pid.yaml (vector gains
// ctrl.kp[i], a subsystem with its own parameters, a robot model).
//
// The input is written at puma560/fuzz_params.yaml of a private copy of diagrams/ with tests/fuzz/fixtures/
// beside it (fuzz_folder.hpp). Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/parameter_set.hpp"
#include "scheduler/simulator.hpp"
#include "tests/fuzz/fuzz_folder.hpp"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  blocksim::fuzz::make_folder("fuzz_params.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzz::load_input(data, size, [](const std::string& path) {
    const blocksim::ParameterSet set = blocksim::ParameterSet::from_file(path);
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    for (const char* diagram : {"pd_mass.yaml", "pid.yaml"}) {
      try {
        auto d = blocksim::Diagram::load((dir / diagram).string(), set);
        blocksim::check_solver(*d, d->solver());
        blocksim::Context ctx(d);
      } catch (const blocksim::InputError&) {
        // Refused for this diagram (e.g. a parameter it does not have); the other may take it.
      }
    }
  });
}
