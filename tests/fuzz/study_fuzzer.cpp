// libFuzzer target: a study file from arbitrary bytes through load_study, all that `blocksim study` checks
// before it starts tuning (every path it names must exist; ids, names, signals, figures, bounds).
//
// The input is written at puma560/fuzz_input.yaml of a private copy of diagrams/ with tests/fuzz/fixtures/
// beside it (fuzz_folder.hpp), so the shipped studies (seeds) and the fixture study find the tune specs,
// diagrams, reference table and robot file they name. Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_folder.hpp"
#include "tuning/study_spec.hpp"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  blocksim::fuzz::make_folder("fuzz_input.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzz::load_input(data, size,
                                    [](const std::string& path) { blocksim::tune::load_study(path); });
}
