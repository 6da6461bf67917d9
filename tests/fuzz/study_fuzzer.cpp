// libFuzzer target: a study file from arbitrary bytes through load_study, all that `blocksim study` checks
// before it starts tuning (every path it names must exist; ids, names, signals, figures, bounds), and the
// same bytes through the study's reader of its reference table (read_reference_csv:
// controller,link,<metrics.csv columns>, the CSV a study's `reference:` names), which the study reads before
// it tunes too; and through the study's reader of a sweep's table (read_sweep_csv: sweep.csv, which the
// study reads back after each sweep) against the fixture sweep spec pd_mass_sweep.yaml (axes m, kd; terms
// mse, peak_force).
//
// The input is written at puma560/fuzz_input.yaml of a private copy of diagrams/ with tests/fuzz/fixtures/
// beside it (fuzz_folder.hpp), so the shipped studies (seeds) and the fixture study find the tune specs,
// diagrams, reference table and robot file they name; the reference tables (paper_tables.csv, the fixture's)
// are seeds too, with tests/fuzz/seeds/study/ (quoted, empty and odd number cells; sweep.csv files, one with
// a quoted multi-line error). Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>

#include "tests/fuzz/fuzz_folder.hpp"
#include "tuning/spec.hpp"
#include "tuning/study/phases.hpp"
#include "tuning/study_run.hpp"
#include "tuning/study_spec.hpp"

namespace {
std::optional<blocksim::tuning::Spec> g_sweep_spec;
}

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const std::filesystem::path input = blocksim::fuzz::make_folder("fuzz_input.yaml");
  g_sweep_spec = blocksim::tuning::load_spec((input.parent_path() / "pd_mass_sweep.yaml").string());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzz::load_input(data, size, [](const std::string& path) {
    try {
      blocksim::tuning::load_study(path);
    } catch (const blocksim::InputError&) {
      // Bad as a study; it may still be a reference table.
    }
    try {
      (void)blocksim::tuning::read_reference_csv(path);
    } catch (const blocksim::InputError&) {
      // Bad as a reference table; it may still be a sweep.csv.
    }
    (void)blocksim::tuning::read_sweep_csv(path, *g_sweep_spec);
  });
}
