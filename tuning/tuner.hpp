#pragma once
// `blocksim tune`: a tune spec driven to the end by the PSO core, with a checkpoint after every iteration,
// progress on stderr, and the outputs (best.yaml, convergence.csv/.png, the best run's scopes, a summary).
// Kept out of apps/ so it can be tested in-process; the command adds only argument parsing and signals.
#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tuning/pso/run.hpp"

namespace blocksim::tuning {

class Cluster;

// Every member has a default (the `{}`s say so to GCC), so a designated initializer names only what it sets:
// run_tune({.spec = spec, .quiet = true}, out, err).
struct TuneArgs {
  std::string spec{};
  std::string out{};  // "" = out/tune/<spec file stem>/
  std::optional<std::uint64_t> seed{};
  std::optional<std::size_t> iterations{}, particles{};
  // Overrides pso.variant; a variant other than the spec's brings its own w, c1, c2 (Options::defaults:
  // constriction c1 = c2 = 2.05), every other pso setting stays the spec's.
  std::optional<pso::Variant> variant{};
  unsigned threads = 0;  // 0 = all cores
  bool resume = false;
  // Checked after every iteration: when set, the run stops there (checkpoint written, resumable).
  const std::atomic<bool>* stop = nullptr;
  // Called after every iteration (after the checkpoint is written) when set; returning false stops there as
  // `stop` does. The Python binding's progress callback.
  std::function<bool(const pso::Swarm&)> after_iteration{};
  bool terminal = false;  // progress bar (stderr is a terminal) or plain lines
  bool plot = true;       // convergence.png through gnuplot
  bool quiet = false;     // no progress and no summary
  // Rank 0 of an MPI job (tuning/cluster.hpp): the other ranks evaluate too; null: this process only.
  Cluster* cluster = nullptr;
};

struct TuneOutcome {
  bool interrupted = false;
  pso::RunResult result;
  std::string out_dir;
  std::string checkpoint;
  std::vector<std::string> names;  // tunables, in spec order
};

// The checkpoint file inside an output directory.
std::string checkpoint_path(const std::string& out_dir);
// out/tune/<stem>/ for a spec path.
std::string default_out_dir(const std::string& spec);

// Throws InputError for a bad spec, CheckpointError for a checkpoint that cannot be resumed, and
// std::runtime_error for files that cannot be written. The summary goes to `out`, progress and notes to
// `err`.
TuneOutcome run_tune(const TuneArgs& args, std::ostream& out, std::ostream& err);

// Another rank of an MPI job: reads the same spec, builds the same evaluator and evaluates what rank 0 hands
// over until it says stop. Writes nothing; a spec that does not load goes to rank 0, which reports it.
void serve_tune(const TuneArgs& args, Cluster& cluster);

}  // namespace blocksim::tuning
