#pragma once
// The simulation loop and its solvers: euler, rk4 (fixed step, scheduler/solver_fixed.cpp), dopri5
// (adaptive Dormand–Prince 5(4), scheduler/solver_dopri5.cpp), bdf and adams (SUNDIALS CVODE,
// scheduler/solver_cvode.cpp), behind scheduler/solver.hpp over the run state of scheduler/engine.hpp.
//
// A major step at time t: every block's outputs in execution order (discrete blocks only at their sample
// hits; between hits they hold), a check that nothing is NaN/Inf, the scope row if t is a log time, then the
// discrete updates of the blocks that hit. Then the solver advances the continuous states to the next major
// time, which is never past a breakpoint (step/pulse edge), a sample hit, a located zero crossing or (dopri5)
// a log time. At a crossing the left limit is logged, the blocks handle the event, and the right limit is
// logged at the same t (docs/ARCHITECTURE.md, "Events").
//
// Blocks whose outputs reach neither a state nor a recorded scope are not run at all (a forward-kinematics
// block wired only to a terminator, or every block behind a scope the run does not record): block outputs
// have no side effects, so nothing observable changes, but such a block's NaN is not reported either.
#include <atomic>
#include <string>
#include <vector>

#include "scheduler/context.hpp"

namespace blocksim {

// Looks at a run after every row it records; returning false stops the run there (RunResult::stopped). The
// tuner uses it to stop a run whose objective is already worse than it needs to be. Called in the step loop:
// must not allocate.
class RunMonitor {
 public:
  virtual ~RunMonitor() = default;
  virtual bool keep_going(const Context& ctx, double t) = 0;
};

struct RunOptions {
  bool record = true;  // fill the scope logs
  // Which scope logs to fill (by index into Context::logs()); empty = all of them. The tuner records only the
  // scopes its objective reads.
  std::vector<int> scopes;
  double wall_budget_s = 0;                   // > 0: stop with an error past this much wall time
  const std::atomic<bool>* cancel = nullptr;  // set from another thread (SIGINT) to stop early
  RunMonitor* monitor = nullptr;
  // Non-empty: the recorded scopes stream their rows to STREAM_DIR/FILE.partial as the run goes, in bounded
  // memory (`blocksim run`), instead of keeping them in their logs (which stay empty, so a monitor sees no
  // rows); write_scopes(ctx, STREAM_DIR, ok) then renames the files. Empty (the tuner): logs in memory.
  // The rows go to their files on one writer thread per run (scheduler/scope_log_thread.hpp); the simulation
  // waits only when a scope has log_queue_rows rows queued (>= 2; the queue's memory, fixed at the start).
  // An error of a writer (disk full) stops the run with "scope 'NAME': WHY".
  std::string stream_dir;
  size_t log_queue_rows = kDefaultLogQueueRows;
  Context::LogWriterFactory log_writer;  // tests: a writer that is slow or fails; empty: CSV
  bool record_events = false;            // keep every event in RunResult::events
};

// What a run cost, for `blocksim run --stats` (every solver fills what it has; the others stay 0).
struct SolverStats {
  long long steps = 0;                      // accepted steps
  long long rejected = 0;                   // error-test failures
  long long evaluations = 0;                // derivative evaluations (difference-quotient Jacobians included)
  long long jacobians = 0;                  // Jacobian evaluations (bdf, adams)
  long long dq_evaluations = 0;             // of `evaluations`, those of difference-quotient Jacobians
  long long nonlinear_iterations = 0;       // Newton iterations (bdf, adams)
  long long nonlinear_failures = 0;         // Newton convergence failures (bdf, adams)
  long long zero_crossing_evaluations = 0;  // evaluations of the blocks' surfaces
  long long events = 0;                     // located (or, fixed step, detected) crossings handled
  double solve_seconds = 0;                 // wall time from t = 0 to the end of the run, set-up excluded
  // bdf, adams: where the Newton iteration's Jacobian came from, "blocks" (the blocks' partials) or
  // "difference_quotients" (CVODE's, over the derivative function), and for the latter why; empty otherwise.
  std::string jacobian, jacobian_note;
};

// One crossing handled in a run (`blocksim run --events FILE`).
struct EventRecord {
  double t = 0;
  size_t block = 0;           // index into the Diagram's blocks
  int surface = 0;            // index among the block's zero-crossing surfaces
  signed char direction = 0;  // +1 rising, -1 falling
};

struct RunResult {
  bool ok = true;
  bool stopped = false;  // the RunMonitor stopped it (ok is false; not a fault)
  std::string message;   // "block 'plant/dyn' produced NaN at t=1.234"
  std::string block;     // the block that failed, if one did
  double t = 0;          // time reached
  SolverStats stats;
  std::vector<EventRecord> events;  // filled when RunOptions::record_events
  long long log_waits = 0;  // times the simulation waited for the scope writer thread (its queue was full)
};

// Throws InputError where the settings do not suit the diagram (a discrete period that is not a multiple of a
// fixed dt, ...). The Simulator calls it; tools call it to validate early.
void check_solver(const Diagram& diagram, const SolverSpec& solver);

// Runs from t = 0 (resetting the context first) to solver.t_end.
RunResult simulate(Context& ctx, const SolverSpec& solver, const RunOptions& options = {});

}  // namespace blocksim
