#include "tuning/pso/problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace blocksim::pso {

std::string Problem::name(std::size_t d) const {
  if (d < names.size() && !names[d].empty()) return names[d];
  return "x[" + std::to_string(d) + "]";
}

void validate(const Problem& p) {
  if (p.dimension() == 0) throw std::invalid_argument("PSO problem has no dimensions");
  if (p.upper.size() != p.dimension())
    throw std::invalid_argument("PSO problem: " + std::to_string(p.lower.size()) + " lower bounds but " +
                                std::to_string(p.upper.size()) + " upper bounds");
  if (!p.log_scale.empty() && p.log_scale.size() != p.dimension())
    throw std::invalid_argument("PSO problem: log_scale has " + std::to_string(p.log_scale.size()) +
                                " entries for " + std::to_string(p.dimension()) + " dimensions");
  if (!p.names.empty() && p.names.size() != p.dimension())
    throw std::invalid_argument("PSO problem: " + std::to_string(p.names.size()) + " names for " +
                                std::to_string(p.dimension()) + " dimensions");
  for (std::size_t d = 0; d < p.dimension(); ++d) {
    if (!std::isfinite(p.lower[d]) || !std::isfinite(p.upper[d]) || !(p.lower[d] < p.upper[d]))
      throw std::invalid_argument("PSO problem: " + p.name(d) + " needs finite bounds with lower < upper");
    if (p.is_log(d) && !(p.lower[d] > 0.0))
      throw std::invalid_argument("PSO problem: " + p.name(d) +
                                  " is log scale, so its lower bound must be > 0");
  }
  if (!p.objective) throw std::invalid_argument("PSO problem has no objective");
}

double search_lower(const Problem& p, std::size_t d) {
  return p.is_log(d) ? std::log(p.lower[d]) : p.lower[d];
}
double search_upper(const Problem& p, std::size_t d) {
  return p.is_log(d) ? std::log(p.upper[d]) : p.upper[d];
}

double to_user(const Problem& p, std::size_t d, double y) {
  if (!p.is_log(d)) return std::clamp(y, p.lower[d], p.upper[d]);
  // A particle parked on a bound (clamp rule) evaluates the bound itself, not exp(log(bound)) off by an ulp.
  if (y <= search_lower(p, d)) return p.lower[d];
  if (y >= search_upper(p, d)) return p.upper[d];
  return std::clamp(std::exp(y), p.lower[d], p.upper[d]);
}

void to_user(const Problem& p, std::span<const double> y, std::span<double> x) {
  for (std::size_t d = 0; d < p.dimension(); ++d) x[d] = to_user(p, d, y[d]);
}

}  // namespace blocksim::pso
