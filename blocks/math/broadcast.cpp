#include "blocks/math/broadcast.hpp"

#include <limits>

#include <string>
#include <vector>

#include "blocks/framework/block.hpp"

namespace blocksim {

namespace {

template <class Names>
int common_width_of(const Params& p, const Names& names) {
  int n = 1;
  const char* widest = nullptr;
  for (const char* name : names) {
    if (!p.has(name)) continue;
    const int size = static_cast<int>(p.vector(name).size());
    if (size == 0) p.fail(name, "needs at least one number");
    if (size == 1) continue;
    if (n == 1) {
      n = size, widest = name;
    } else if (size != n) {
      p.fail(name, "has " + std::to_string(size) + " components but '" + widest + "' has " +
                       std::to_string(n) + " (each must have 1 or the same number)");
    }
  }
  return n;
}

}  // namespace

int common_width(const Params& p, std::initializer_list<const char*> names) {
  return common_width_of(p, names);
}

int broadcast_common(const Params& p,
                     std::initializer_list<std::pair<const char*, Eigen::VectorXd*>> params) {
  std::vector<const char*> names;
  for (const auto& param : params) names.push_back(param.first);
  const int n = common_width_of(p, names);
  for (const auto& [name, into] : params) *into = broadcast(p, name, n, "the output width");
  return n;
}

int width_fixed_by(const Params& p, std::initializer_list<const char*> names) {
  const int n = common_width(p, names);
  return n > 1 ? n : kInherit;
}

Eigen::VectorXd broadcast(const Params& p, const std::string& name, int n, const std::string& what) {
  const Eigen::VectorXd v = p.vector(name);
  if (v.size() == 1) return Eigen::VectorXd::Constant(n, v(0));
  if (v.size() != n) {
    p.fail(name, "has " + std::to_string(v.size()) + " components but " + what + " is " + std::to_string(n) +
                     " (give 1 or " + std::to_string(n) + ")");
  }
  return v;
}

Eigen::VectorXd broadcast_or(const Params& p, const std::string& name, int n, double fallback,
                             const std::string& what) {
  if (!p.has(name)) return Eigen::VectorXd::Constant(n, fallback);
  return broadcast(p, name, n, what);
}

void require_input_width(const Params& p, int input_width, int n, const std::string& but) {
  if (input_width != n) {
    p.fail_block(p.block_prefix() + "input u has width " + std::to_string(input_width) + " but " + but);
  }
}

IntegratorState integrator_state(const Params& p, int input_width, int n) {
  require_input_width(p, input_width, n,
                      "the output has width " + std::to_string(n) + " (from x0 or the limits)");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  IntegratorState s;
  s.x0 = broadcast(p, "x0", n, "the signal width");
  s.lower = broadcast_or(p, "lower", n, -kInf, "the signal width");
  s.upper = broadcast_or(p, "upper", n, kInf, "the signal width");
  for (int i = 0; i < n; ++i) {
    if (s.lower(i) > s.upper(i)) p.fail("lower", "is above upper");
    if (s.x0(i) < s.lower(i) || s.x0(i) > s.upper(i)) p.fail("x0", "is outside [lower, upper]");
  }
  return s;
}

std::vector<ParamSpec> integrator_params() {
  return {
      param("x0", ParamType::Vector, "0", "initial state"),
      param("lower", ParamType::Vector, "", "lower limit of the state"),
      param("upper", ParamType::Vector, "", "upper limit of the state"),
  };
}

void add_breakpoints(const Eigen::VectorXd& edges, double t_end, std::vector<double>& times) {
  for (double t : edges) {
    if (t > 0 && t <= t_end) times.push_back(t);
  }
}

}  // namespace blocksim
