#pragma once
// Vector parameters that may be written as one number for every component (Simulink's scalar expansion).
// Shared by the blocks of this library that take per-component parameters (sources, saturation, integrators).
#include <Eigen/Dense>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "blocks/framework/params.hpp"

namespace blocksim {

// The common width of the named vector parameters that are present: each has 1 component or the same n
// components. Throws at the first parameter whose size disagrees. Absent parameters are skipped; 1 if none.
int common_width(const Params& p, std::initializer_list<const char*> names);

// The width of the input u and output y of a block whose per-component parameters are `names`: their
// common width when a list makes it more than 1, else kInherit (a single number fixes nothing: it is
// repeated over whatever is wired). A fixed width also settles widths around feedback loops.
int width_fixed_by(const Params& p, std::initializer_list<const char*> names);

// A source's per-component parameters, given as (name, member) pairs: each read into its member as n
// components (a single number is repeated), n their common width, which it returns (the output width).
// `const int n = broadcast_common(p, {{"slope", &slope_}, {"start", &start_}});`
int broadcast_common(const Params& p, std::initializer_list<std::pair<const char*, Eigen::VectorXd*>> params);

// The parameter as n components: a single number is repeated. Throws at the parameter if it has neither
// 1 nor n components. `what` names n in the message ("the input width", "the output width").
Eigen::VectorXd broadcast(const Params& p, const std::string& name, int n, const std::string& what);

// Same, for a parameter that may be absent: absent gives n copies of `fallback`.
Eigen::VectorXd broadcast_or(const Params& p, const std::string& name, int n, double fallback,
                             const std::string& what);

// finalize() of a block whose one input u must be n wide (n fixed by its parameters): fails at the block
// otherwise, with "input u has width W but " + `but` ("x0 has 3 components").
void require_input_width(const Params& p, int input_width, int n, const std::string& but);

// The initial state and limits of an integrator (continuous or discrete), as n components each.
struct IntegratorState {
  Eigen::VectorXd x0, lower, upper;  // absent limits are -inf and +inf
};

// finalize() of the integrators: input u must be as wide as the output (n, fixed by x0 or the limits), else
// it fails at the block; x0, lower and upper are expanded to n, and it fails at lower above upper or at x0
// outside [lower, upper].
IntegratorState integrator_state(const Params& p, int input_width, int n);
// Their schema entries: x0, lower, upper.
std::vector<ParamSpec> integrator_params();

// breakpoints() of a source: the times of `edges` in (0, t_end], where the output jumps or kinks.
void add_breakpoints(const Eigen::VectorXd& edges, double t_end, std::vector<double>& times);

}  // namespace blocksim
