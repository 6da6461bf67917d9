#pragma once
// The solvers behind one small interface. A solver advances the continuous states of an Engine from one major
// step to the next until t_end (or until Engine::major() says stop); the Engine holds everything else: the
// outputs, the derivative evaluations, sample hits, breakpoints, logging and faults. The simulator picks the
// solver once when a run starts.
#include <string>

namespace blocksim {

class Engine;

struct Solver {
  const char* method;  // the solver.method name in diagram files
  bool fixed_step;     // steps on the dt grid (sample times must be multiples of dt)
  void (*run)(Engine& engine);
};

// The solver of a method name (one validated by validate_solver), null if none.
const Solver* find_solver(const std::string& method);

// scheduler/solver_fixed.cpp
void run_euler(Engine& engine);
void run_rk4(Engine& engine);
// scheduler/solver_dopri5.cpp
void run_dopri5(Engine& engine);

}  // namespace blocksim
