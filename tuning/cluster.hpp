#pragma once
// Evaluating beyond this process: other processes (MPI ranks, tuning/mpi/) that evaluate points of the same
// spec. Rank 0 owns the swarm or the sweep, the checkpoint and the outputs; it shares each batch of points
// out point by point between its own threads and the other ranks as they become free, and gets one
// PointResult per point back. Each result is a pure function of its point and bound (tuning/evaluator.hpp),
// so who evaluated what does not change a bit of the outcome. Kept free of MPI so that tuning/ builds without
// it.
#include <atomic>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>

#include "tuning/evaluator.hpp"

namespace blocksim::tuning {

// The parameter set of a point: the tunables (tune) or the swept names (sweep) given their values.
using PointMap = std::function<ParameterSet(std::span<const double> values)>;

// A rank was lost (killed, its node failed) or could not set up. `reported`: the message went to the error
// stream already (with what the caller's note said: the checkpoint and how to resume).
class ClusterError : public std::runtime_error {
 public:
  ClusterError(const std::string& what, bool reported) : std::runtime_error(what), reported_(reported) {}
  bool reported() const { return reported_; }

 private:
  bool reported_;
};

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;  // ranks, this one included
  bool root() const { return rank() == 0; }
  // Threads per rank when --threads is not given: this node's cores shared out over the ranks on it, at most
  // the cores the launcher bound the rank to (ranks x threads = cores: one thread per core, none idle).
  virtual unsigned default_threads() const = 0;

  // --- rank 0 ---
  // Evaluates out.size() points, `dim` values each, row after row in `values`, point i only below bounds[i]
  // (empty: run everything to the end): on `local`'s threads and on every other rank, whoever is free next.
  // Throws ClusterError when a rank is lost; then nothing of this batch is used.
  virtual void evaluate(Evaluator& local, const PointMap& map, std::size_t dim,
                        std::span<const double> values, std::span<const double> bounds,
                        std::span<PointResult> out) = 0;
  // Worker threads over all ranks (known once the other ranks have set up; `local` counts for rank 0).
  virtual unsigned threads(const Evaluator& local) = 0;
  // The early-stop effort of the other ranks (asked of them).
  virtual Evaluator::Effort remote_effort() = 0;
  // Checks that every rank still answers (after a stop request, which a lost rank also causes under mpirun).
  virtual void check_ranks() = 0;
  // What the message of a lost rank adds: the last complete iteration, where it is saved, how to go on.
  virtual void set_loss_note(std::string note) = 0;
  // Set when the job was asked to stop (SIGINT/SIGTERM): then every rank is asked at once whether it still
  // answers, because under mpirun a lost rank is what sends that signal.
  virtual void watch(const std::atomic<bool>* stop) = 0;

  // --- every other rank ---
  // Evaluates what rank 0 hands over until rank 0 says stop. `local` is null when setting up failed (the same
  // spec, read on this rank): then `setup_error` goes to rank 0, which reports it.
  virtual void serve(Evaluator* local, const PointMap& map, const std::string& setup_error) = 0;
};

// A pso::Evaluator over a cluster (rank 0 of `blocksim tune`).
class ClusterEvaluator final : public pso::Evaluator {
 public:
  ClusterEvaluator(Cluster& cluster, tuning::Evaluator& local, PointMap map)
      : cluster_(cluster), local_(local), map_(std::move(map)) {}
  void evaluate(const pso::Problem& problem, std::span<const double> points,
                std::span<pso::Evaluation> out) override {
    evaluate_within(problem, points, {}, out);
  }
  void evaluate_within(const pso::Problem& problem, std::span<const double> points,
                       std::span<const double> bounds, std::span<pso::Evaluation> out) override;

 private:
  Cluster& cluster_;
  tuning::Evaluator& local_;
  PointMap map_;
  std::vector<PointResult> results_;
};

}  // namespace blocksim::tuning
