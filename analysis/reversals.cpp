#include "analysis/reversals.hpp"

#include <cmath>
#include <stdexcept>

namespace blocksim::analysis {

std::size_t count_reversals(std::span<const double> x, double threshold) {
  if (!(threshold > 0)) throw std::invalid_argument("the reversal threshold must be > 0");
  if (x.size() < 2) return 0;
  const double first = x[0];
  double ext = first;
  int dir = 0;
  std::size_t reversals = 0;
  for (std::size_t k = 1; k < x.size(); ++k) {
    const double v = x[k];
    if (dir >= 0 && v > ext) {
      ext = v;
      if (dir == 0 && v - first >= threshold) dir = 1;
    } else if (dir <= 0 && v < ext) {
      ext = v;
      if (dir == 0 && first - v >= threshold) dir = -1;
    } else if (dir > 0 && ext - v >= threshold) {
      ++reversals, dir = -1, ext = v;
    } else if (dir < 0 && v - ext >= threshold) {
      ++reversals, dir = 1, ext = v;
    }
  }
  return reversals;
}

double reversals_per_s(std::span<const double> t, std::span<const double> x, double threshold) {
  if (t.size() != x.size()) throw std::invalid_argument("reversals_per_s: t and x differ in length");
  const std::size_t n = count_reversals(x, threshold);
  if (t.size() < 2) return 0;
  const double span = t.back() - t.front();
  return span > 0 ? static_cast<double>(n) / span : 0.0;
}

double root_mean_square(std::span<const double> x) {
  if (x.empty()) return 0;
  double s = 0;
  for (const double v : x) s += v * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

}  // namespace blocksim::analysis
