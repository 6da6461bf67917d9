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
  std::string method = "rk4";  // euler | rk4 | dopri5
  double t_end = 10.0;
  double dt = 1e-3;                       // fixed step (euler, rk4); initial step hint for dopri5
  double log_dt = 0.0;                    // 0: same as dt
  double rtol = 1e-6;                     // dopri5
  double atol = 1e-9;                     // dopri5
  double max_step = 0;                    // dopri5, 0: no limit beyond log_dt
  std::map<std::string, SourceLoc> locs;  // where each field was written (for errors)
  SourceLoc loc;
};

struct SampleTimeSpec {
  double period = 0;
  double offset = 0;
  SourceLoc loc;
};

struct BlockSpec {
  std::string name;
  std::string type;
  std::map<std::string, GivenParam> params;
  std::map<std::string, GivenParam> subsystem_parameters;  // type subsystem: its `parameters` map
  std::optional<SampleTimeSpec> sample_time;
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
  std::vector<std::pair<std::string, ParamExpr>> parameters;  // in file order
  std::map<std::string, SourceLoc> parameter_locs;
  std::vector<BlockSpec> blocks;
  std::vector<ConnectionSpec> connections;
};

DiagramSpec load_diagram_spec(const std::string& path);

// Checks solver settings (dt > 0, t_end >= 0, step count within 10^9, log_dt a multiple of dt, ...).
void validate_solver(const SolverSpec& s);

}  // namespace blocksim
