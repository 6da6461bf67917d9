// libFuzzer target: load + flatten + compile a diagram from arbitrary bytes, then build its Context and check
// its solver settings (everything `blocksim validate` and the start of `blocksim run` do). Bad input must end
// in InputError; anything else (a crash, a sanitizer report, another exception, a hang) is a defect.
//
// The input is written to a file inside a private copy of diagrams/, at puma560/fuzz_input.yaml, so that
// the paths real diagrams use (subsystem plant.yaml, robot ../robots/puma560.yaml) resolve and the fuzzer
// reaches the subsystem and robot-model code. Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"
#include "util/input_error.hpp"

namespace {

namespace fs = std::filesystem;

fs::path g_root;   // the private copy of diagrams/
fs::path g_input;  // where each input is written

void remove_root() {
  std::error_code ec;
  fs::remove_all(g_root, ec);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  std::string tmpl = (fs::temp_directory_path() / "blocksim_fuzz_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    std::perror("mkdtemp");
    std::abort();
  }
  g_root = tmpl;
  std::atexit(remove_root);
  fs::copy(fs::path(BLOCKSIM_SOURCE_DIR) / "diagrams", g_root, fs::copy_options::recursive);
  g_input = g_root / "puma560" / "fuzz_input.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(g_input, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    auto diagram = blocksim::Diagram::load(g_input.string());
    blocksim::check_solver(*diagram, diagram->solver());
    blocksim::Context ctx(diagram);
  } catch (const blocksim::InputError&) {
    // The expected outcome for almost every input.
  }
  // Any other exception escapes: libFuzzer reports it (uncaught exception -> abort) with the input saved.
  return 0;
}
