// libFuzzer target: a study file from arbitrary bytes through load_study, all that `blocksim study` checks
// before it starts tuning (every path it names must exist; ids, names, signals, figures, bounds), and the
// same bytes through the study's reader of its reference table (read_reference_csv:
// controller,link,<metrics.csv columns>, the CSV a study's `reference:` names), which the study reads before
// it tunes too.
//
// The input is written at puma560/fuzz_input.yaml of a private copy of diagrams/ with tests/fuzz/fixtures/
// beside it (fuzz_folder.hpp), so the shipped studies (seeds) and the fixture study find the tune specs,
// diagrams, reference table and robot file they name; the reference tables (paper_tables.csv, the fixture's)
// are seeds too, with tests/fuzz/seeds/study/ (quoted, empty and odd number cells). Built and run by
// tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_folder.hpp"
#include "tuning/study_run.hpp"
#include "tuning/study_spec.hpp"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  blocksim::fuzz::make_folder("fuzz_input.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzz::load_input(data, size, [](const std::string& path) {
    try {
      blocksim::tuning::load_study(path);
    } catch (const blocksim::InputError&) {
      // Bad as a study; it may still be a reference table.
    }
    (void)blocksim::tuning::read_reference_csv(path);
  });
}
