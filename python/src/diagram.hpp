#pragma once
// The binding's diagram and run objects (diagram_binding.cpp), shared with the Python-objective tuner
// (objective_binding.cpp), which runs the same compiled diagram and hands its runs to Python as Results.
#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"

namespace blocksim::python {

// One finished run: its Context (whose scope logs the arrays view), what simulate() returned, the settings.
struct Result {
  std::shared_ptr<Context> ctx;
  RunResult run;
  SolverSpec solver;
  double wall_time = 0;   // simulate()
  double setup_time = 0;  // building the Context (its blocks, parameters and logs) before it
};

// One run of `diagram` with `set`, timed (setup_time, wall_time); `cancel` as RunOptions::cancel. Without
// the GIL.
std::shared_ptr<Result> run_once(const std::shared_ptr<const Diagram>& diagram, const ParameterSet& set,
                                 const SolverSpec& solver, const std::atomic<bool>* cancel);

// The solver settings of a run: the diagram's, with what the call gave (None: the diagram's), as
// apps::solver_with does for the command line's --t-end, --solver, --dt.
SolverSpec solver_of(const Diagram& d, pybind11::handle t_end, pybind11::handle method, pybind11::handle dt);

class PyDiagram {
 public:
  PyDiagram(std::string path, ParameterSet base);

  const Diagram& diagram() const { return *d_; }
  const std::shared_ptr<const Diagram>& compiled() const { return d_; }
  const std::string& path() const { return path_; }

  // One run, as `blocksim run DIAGRAM --set ...` makes it: settings that are given recompile the diagram
  // with them (they may change widths), then one Context and simulate(), with the GIL released.
  std::shared_ptr<Result> run(pybind11::handle set, pybind11::handle t_end, pybind11::handle method,
                              pybind11::handle dt) const;

  // Many runs of this compiled diagram, each with its own Context built from its settings (no recompile:
  // the tuner's way, tuning/evaluator.cpp), on the tuner's pool; results in the order of `sets`.
  std::vector<std::shared_ptr<Result>> run_many(pybind11::handle sets, unsigned threads,
                                                pybind11::handle t_end, pybind11::handle method,
                                                pybind11::handle dt) const;

 private:
  std::string path_;
  ParameterSet base_;
  std::shared_ptr<const Diagram> d_;
};

}  // namespace blocksim::python
