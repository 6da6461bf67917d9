// libFuzzer target: a tuner checkpoint (checkpoint.txt of a tune output folder, tuning/pso/checkpoint.hpp)
// from arbitrary bytes, read the way `blocksim tune --resume` reads it (tuner.cpp run_tune): the spec
// tests/fuzz/fixtures/pd_mass_resume_tune.yaml loaded once, its Evaluator and PSO problem and options built,
// then Swarm::resume on the input and, when the swarm is not done, one iteration (two short simulations), so
// that a state the reader lets through must be one the swarm can move. CheckpointError is the expected end
// of a bad checkpoint (the command prints it and exits 2), as InputError is; anything else is a defect.
//
// Seeds: tests/fuzz/seeds/checkpoint/, written by `blocksim tune` on that spec. Built and run by
// tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "scheduler/diagram.hpp"
#include "tests/fuzz/fuzz_folder.hpp"
#include "tuning/evaluator.hpp"
#include "tuning/pso/checkpoint.hpp"
#include "tuning/pso/swarm.hpp"
#include "tuning/spec.hpp"

namespace {

struct Tune {
  blocksim::tuning::Spec spec;
  std::unique_ptr<blocksim::tuning::Evaluator> ev;
  std::optional<blocksim::pso::Problem> problem;
  blocksim::pso::Options options;
};

Tune* g_tune = nullptr;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const std::filesystem::path input = blocksim::fuzz::make_folder("checkpoint.txt");
  const std::string spec_path = (input.parent_path() / "pd_mass_resume_tune.yaml").string();
  g_tune = new Tune;
  g_tune->spec = blocksim::tuning::load_spec(spec_path);
  blocksim::tuning::require_tunables(g_tune->spec);
  // What tuner.cpp's options_for gives without command-line overrides.
  g_tune->options = g_tune->spec.pso;
  g_tune->options.penalty = g_tune->spec.penalty;
  blocksim::pso::validate(g_tune->options);
  // One thread: the pool starts no worker.
  g_tune->ev = std::make_unique<blocksim::tuning::Evaluator>(blocksim::Diagram::load(g_tune->spec.diagram),
                                                           g_tune->spec, 1);
  g_tune->problem = blocksim::tuning::make_problem(g_tune->spec, *g_tune->ev);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzz::load_input(data, size, [](const std::string& path) {
    try {
      blocksim::pso::Swarm swarm = blocksim::pso::Swarm::resume(*g_tune->problem, g_tune->options, path);
      swarm.step(*g_tune->ev);
      (void)swarm.best_position();
    } catch (const blocksim::pso::CheckpointError&) {
      // The expected outcome for almost every input.
    }
  });
}
