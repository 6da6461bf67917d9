#pragma once
// The progress= callback of blocksim.tune and blocksim.sweep, called from the tuner's own hooks
// (TuneArgs::after_iteration, SweepArgs::after_chunk) on the thread that runs them, which holds no GIL: each
// call takes the GIL. An exception of the callback is kept, the hook returns false (the tuner stops after
// the current iteration, cleanly, its files written), and raise_if_failed() raises it once the tuner is done.
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "python/src/errors.hpp"
#include "tuning/pso/swarm.hpp"

namespace blocksim::python {

class ProgressCallback {
 public:
  // `callback` None: no calls.
  explicit ProgressCallback(pybind11::object callback);
  ~ProgressCallback();

  // progress(iteration, best, info), info = {"iterations" (planned), "swarm_best", "mean", "worst",
  // "evaluations", "failures", "seconds", "best_position" {name: value}}. False when the callback returned
  // False or raised.
  bool operator()(const pso::Swarm& swarm);
  // progress(done, best, info), info = {"runs" (all), "failed"}, best None while no run is ok.
  bool operator()(std::size_t done, std::size_t total, double best, std::size_t failed);

  bool stopped() const { return stopped_; }  // by a False
  // With the GIL held: raises what the callback raised.
  void raise_if_failed() { error_.raise_if_kept(); }

 private:
  bool call(pybind11::object iteration, pybind11::object best, pybind11::dict info);

  pybind11::object callback_;
  bool stopped_ = false;
  DeferredError error_;
};

}  // namespace blocksim::python
