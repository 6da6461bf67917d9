// libFuzzer target: load + flatten + compile a diagram from arbitrary bytes, then build its Context and check
// its solver settings (everything `blocksim validate` and the start of `blocksim run` do). Bad input must end
// in InputError; anything else (a crash, a sanitizer report, another exception, a hang) is a defect.
//
// The input is written at puma560/fuzz_input.yaml of a private copy of diagrams/ (fuzz_folder.hpp), so that
// the paths real diagrams use (subsystem plant.yaml, robot ../robots/puma560.yaml) resolve and the fuzzer
// reaches the subsystem and robot-model code. Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"
#include "tests/fuzz/fuzz_folder.hpp"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  blocksim::fuzz::make_folder("fuzz_input.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzz::load_input(data, size, [](const std::string& path) {
    auto diagram = blocksim::Diagram::load(path);
    blocksim::check_solver(*diagram, diagram->solver());
    blocksim::Context ctx(diagram);
  });
}
