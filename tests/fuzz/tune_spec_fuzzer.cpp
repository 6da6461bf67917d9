// libFuzzer target: a tune or sweep spec from arbitrary bytes, through everything `blocksim tune` and
// `blocksim sweep` check before their first simulation: load_spec, the diagram it names, and the Evaluator,
// which compiles the objective against the diagram's scopes, applies the run overrides to its solver and
// builds one Context per scenario with the tunables at the middle of their ranges.
//
// The input is written at puma560/fuzz_input.yaml of a private copy of diagrams/ with tests/fuzz/fixtures/
// beside it (fuzz_folder.hpp): the shipped specs (seeds) name diagrams there, the fixtures a small PD loop
// that is quick to build. Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>

#include "scheduler/diagram.hpp"
#include "tests/fuzz/fuzz_folder.hpp"
#include "tuning/evaluator.hpp"
#include "tuning/spec.hpp"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  blocksim::fuzz::make_folder("fuzz_input.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzz::load_input(data, size, [](const std::string& path) {
    const blocksim::tuning::Spec spec = blocksim::tuning::load_spec(path);
    // One thread: the pool starts no worker, and the checks are the same as with many.
    const blocksim::tuning::Evaluator ev(blocksim::Diagram::load(spec.diagram), spec, 1);
  });
}
