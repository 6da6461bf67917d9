#pragma once
// The solvers behind one interface. A Solver advances the continuous states of an Engine one step at a time
// toward a stop time it never passes (a sample hit, a breakpoint, t_end: it lands there exactly), keeps a
// dense output of its last step for event location and interpolated log rows, and restarts from the
// Engine's states after an event changed them. The Engine (scheduler/engine.hpp) holds everything else:
// outputs, derivative evaluations, sample hits, breakpoints, events, logging and faults; its step loop
// (scheduler/step_loop.cpp) is the same for every solver.
//
// Every solver is one row of solver_table(): the diagram loader, the tune spec, the command line and the
// catalogue all read their names and summaries there.
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "util/input_error.hpp"

namespace blocksim {

class Engine;
struct SolverStats;

class Solver {
 public:
  virtual ~Solver() = default;
  // (Re)starts from the Engine's time and states: at t = 0, and after an event or a breakpoint changed them
  // (a multistep method forgets its history there).
  virtual void restart() = 0;
  // One accepted step from the Engine's time toward `stop` (stop > t), never past it, landing on it exactly
  // when it gets there. Leaves the new states in Engine::x() and returns the time reached; returns a NaN
  // when the step failed (the solver called Engine::fail first).
  virtual double step(double stop) = 0;
  // The states at t inside the last step (between the Engine's time before it and the time it returned),
  // into x: the method's dense output.
  virtual void interpolate(double t, double* x) = 0;
  // Adds what only the solver counts (Jacobians, nonlinear iterations) to the run's statistics.
  virtual void add_stats(SolverStats& /*stats*/) const {}
};

struct SolverInfo {
  const char* method;   // the solver.method name in diagram files, tune specs and --solver
  bool fixed_step;      // steps on the dt grid (sample times must be multiples of dt); no event location
  bool lands_on_logs;   // ends a step on each log time (else log rows come from its dense output)
  // Its first stage of a step reads the outputs the major step computed (rk4's and Euler's k1, dopri5's
  // first stage) instead of computing them; false where every derivative evaluation computes the outputs it
  // reads (CVODE), so that a major step nothing else looks at may leave them out (Engine::lean_majors_).
  bool reuses_major_outputs;
  const char* summary;  // one line for errors and the docs
  std::unique_ptr<Solver> (*make)(Engine& engine);
};

// Every solver, in the order the docs list them.
std::span<const SolverInfo> solver_table();
// The solver of a method name, null if none.
const SolverInfo* find_solver(std::string_view method);
// "euler, rk4, dopri5, bdf, adams": for messages.
std::string solver_names();
// Throws the InputError of a method that is not in the table, at `loc`, with "did you mean" and the list.
void require_solver(const std::string& method, const SourceLoc& loc);

// scheduler/solver_fixed.cpp
std::unique_ptr<Solver> make_euler(Engine& engine);
std::unique_ptr<Solver> make_rk4(Engine& engine);
// scheduler/solver_dopri5.cpp
std::unique_ptr<Solver> make_dopri5(Engine& engine);
// scheduler/solver_cvode.cpp
std::unique_ptr<Solver> make_bdf(Engine& engine);
std::unique_ptr<Solver> make_adams(Engine& engine);

}  // namespace blocksim
