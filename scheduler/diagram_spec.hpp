#pragma once
// A diagram file as written (format: README, "Diagram files"), before subsystems are flattened.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scheduler/param_eval.hpp"
#include "scheduler/param_expr.hpp"

namespace blocksim {

struct SolverSpec {
  std::string method = "rk4";  // a name in solver_table() (scheduler/solver.hpp)
  double t_end = 10.0;
  double dt = 1e-3;         // fixed step (euler, rk4); first step of dopri5 unless initial_step is set
  double log_dt = 0.0;      // 0: same as dt
  double rtol = 1e-6;       // variable-step solvers
  double atol = 1e-9;       // variable-step solvers (a block's `atol` overrides it for its states)
  double max_step = 0;      // variable-step solvers, 0: no limit
  double initial_step = 0;  // variable-step solvers, 0: dopri5 starts at dt, bdf/adams estimate it
  int max_order = 0;        // bdf (1-5, default 5), adams (1-12, default 12)
  // bdf, adams: "auto" assembles the Newton iteration's Jacobian from the blocks' partials where every block
  // on a path from a state to a derivative provides them, else takes CVODE's difference quotients; "dq"
  // always takes the difference quotients.
  std::string jacobian = "auto";
  double event_tol = 1e-15;  // a crossing is located to within event_tol * max(1, |t|) seconds
  // A state or signal past this magnitude stops the run like a NaN does, naming the block and the time: no
  // physical diagram reaches it, a diverging one does long before it overflows.
  double max_magnitude = 1e100;
  // Zeno behaviour: more than zeno_events events within zeno_span seconds (a cascade at one instant, bounces
  // that come ever faster, chatter: more than 10^6 events per second by default) stop the run.
  int zeno_events = 10;
  double zeno_span = 1e-5;
  std::map<std::string, SourceLoc> locs;  // where each field was written (for errors)
  SourceLoc loc;
};

// A discrete block's sample time: a period, or [period, offset]. Each is a number or an expression over the
// diagram parameters (`$Ts`, `2*$Ts`), so that a sweep or a tuner can vary it; period and offset hold the
// values evaluated with the compiled parameters (evaluate_sample_time gives those of other parameters).
struct SampleTimeSpec {
  double period = 0;
  double offset = 0;
  ParamExpr period_expr, offset_expr;
  SourceLoc loc;
};

struct BlockSpec {
  std::string name;
  std::string type;
  std::map<std::string, GivenParam> params;
  std::map<std::string, GivenParam> subsystem_parameters;  // type subsystem: its `parameters` map
  std::optional<SampleTimeSpec> sample_time;
  std::vector<double> atol;  // its states' own absolute tolerance (one, or one per state); empty: solver's
  SourceLoc atol_loc;
  SourceLoc loc;       // the block's entry
  SourceLoc type_loc;  // its `type:` value
};

struct PortRef {
  std::string block;
  std::string port;  // empty: the block's only port
};

struct ConnectionSpec {
  PortRef from, to;
  SourceLoc loc;
};

struct DiagramSpec {
  std::string file;  // path as given
  std::string dir;   // folder of the file (relative paths inside are relative to it)
  std::string name;
  SolverSpec solver;
  // `algebraic_loops: solve`: each loop of direct-feedthrough blocks is solved by Newton's method at every
  // evaluation (scheduler/algebraic_loop.hpp); the default `error` refuses such a diagram.
  bool solve_loops = false;
  std::vector<std::pair<std::string, ParamExpr>> parameters;  // in file order
  std::map<std::string, SourceLoc> parameter_locs;
  std::vector<BlockSpec> blocks;
  std::vector<ConnectionSpec> connections;
};

DiagramSpec load_diagram_spec(const std::string& path);

// `given` with its period and offset evaluated in `scope` (the diagram parameters visible to the block) and
// checked: one number each, period > 0, offset in [0, period). Errors point at the sample_time.
SampleTimeSpec evaluate_sample_time(const SampleTimeSpec& given, const ScopeValues& scope);

// Checks solver settings (dt > 0, t_end >= 0, step count within 10^9, log_dt a multiple of dt, ...).
void validate_solver(const SolverSpec& s);
// "FILE:LINE:COL: warning: solver rk4 ignores rtol (…)" for each key given that the method does not read.
std::vector<std::string> solver_warnings(const SolverSpec& s);

}  // namespace blocksim
