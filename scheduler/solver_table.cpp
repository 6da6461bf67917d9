// The one list of solvers: the loader, the tune spec, the command line and the docs read it.
#include <algorithm>

#include "scheduler/solver.hpp"

namespace blocksim {

std::span<const SolverInfo> solver_table() {
  static constexpr SolverInfo kSolvers[] = {
      {"euler", true, true, true, "forward Euler, fixed step dt", make_euler},
      {"rk4", true, true, true, "classical Runge-Kutta 4, fixed step dt", make_rk4},
      {"dopri5", false, true, true,
       "Dormand-Prince 5(4), adaptive (rtol, atol), for non-stiff systems; locates zero crossings",
       make_dopri5},
      {"bdf", false, false, false,
       "SUNDIALS CVODE BDF, orders 1-5, Newton with a dense direct solver, for stiff systems; locates zero "
       "crossings",
       make_bdf},
      {"adams", false, false, false,
       "SUNDIALS CVODE Adams-Moulton, orders 1-12, for smooth non-stiff systems at tight tolerances; locates "
       "zero crossings",
       make_adams},
  };
  return kSolvers;
}

const SolverInfo* find_solver(std::string_view method) {
  const auto table = solver_table();
  const auto it = std::find_if(table.begin(), table.end(), [&](const SolverInfo& s) { return method == s.method; });
  return it == table.end() ? nullptr : &*it;
}

std::string solver_names() {
  std::string names;
  for (const SolverInfo& s : solver_table()) names += (names.empty() ? "" : ", ") + std::string(s.method);
  return names;
}

void require_solver(const std::string& method, const SourceLoc& loc) {
  if (find_solver(method) != nullptr) return;
  InputError err(loc, "unknown solver method '" + method + "'");
  std::vector<std::string> names;
  for (const SolverInfo& s : solver_table()) names.emplace_back(s.method);
  const std::string guess = closest_match(method, names);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  std::string fixed, variable;
  for (const SolverInfo& s : solver_table()) {
    std::string& to = s.fixed_step ? fixed : variable;
    to += (to.empty() ? "" : ", ") + std::string(s.method);
  }
  const std::string list =
      "the solvers are: " + fixed + " (fixed step dt); " + variable + " (variable step, rtol/atol; bdf for stiff systems)";
  err.add_note(list);
  throw err;
}

}  // namespace blocksim
