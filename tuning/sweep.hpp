#pragma once
// `blocksim sweep SPEC`: the tuner's evaluator over a grid (Cartesian product, first axis slowest) or a
// seeded Monte-Carlo sample (uniform in each range; Xoshiro256** from the seed, one draw per axis in spec
// order per sample) of parameters, optionally on top of fixed ones (`--params best.yaml`: the tuned gains).
// Writes sweep.csv: run, the swept parameters, each objective term (mean over scenarios), the total, a status
// (ok, undefined: a metric is NaN, failed: the run failed) and the error message.
#include <atomic>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "tuning/spec.hpp"

namespace blocksim::tuning {

class Cluster;

// Every member has a default (the `{}`s say so to GCC), so a designated initializer names only what it sets.
struct SweepArgs {
  std::string spec{};
  std::string out{};  // "" = out/sweep/<spec file stem>/
  std::string params_file{};
  std::vector<std::string> sets{};  // NAME=VALUE, after params_file
  unsigned threads = 0;
  bool terminal = false;
  bool quiet = false;
  // Rank 0 of an MPI job (tuning/cluster.hpp): rows go to every rank; null: this process only.
  Cluster* cluster = nullptr;
  // Checked after every chunk of rows when set: the sweep then stops, writing nothing (interrupted).
  const std::atomic<bool>* stop = nullptr;
  // Called after every chunk of rows when set, with the rows done, all rows, the best total so far (+inf
  // while none is ok) and the failures so far; returning false stops there as `stop` does. The Python
  // binding's progress callback.
  std::function<bool(std::size_t done, std::size_t total, double best, std::size_t failed)> after_chunk{};
};

struct SweepOutcome {
  bool interrupted = false;
  std::size_t runs = 0, failed = 0, undefined = 0;
  std::string csv;  // path of sweep.csv
};

// One row of axis values per run.
std::vector<std::vector<double>> sweep_points(const Sweep& sweep);

std::string default_sweep_dir(const std::string& spec);

// Throws InputError for a bad spec or parameter file, std::runtime_error when files cannot be written.
SweepOutcome run_sweep(const SweepArgs& args, std::ostream& out, std::ostream& err);

// Another rank of an MPI job: the same spec and fixed parameters, evaluating the rows rank 0 hands over.
void serve_sweep(const SweepArgs& args, Cluster& cluster);

}  // namespace blocksim::tuning
