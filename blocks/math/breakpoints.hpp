#pragma once
// The breakpoint search and checks of the lookup tables (lookup_1d, lookup_2d), so that both find a
// point's segment, and refuse a table, the same way.
#include <Eigen/Dense>
#include <algorithm>
#include <string>

#include "blocks/framework/params.hpp"

namespace blocksim {

// Parameter `name` as breakpoints: at least two, strictly increasing (a repeated breakpoint would make the
// slope of its segment 0/0). Fails at the parameter otherwise.
Eigen::VectorXd read_breakpoints(const Params& p, const std::string& name);

// The segment [x_j, x_j+1] with x_j <= u < x_j+1, for j in 0…n-2: below x_1 the first, from x_n on the last
// (so that linear extrapolation extends the end segments). x holds n >= 2 strictly increasing values.
inline Eigen::Index segment(const Eigen::VectorXd& x, double u) {
  const double* first = x.data();
  const auto above = std::upper_bound(first + 1, first + x.size() - 1, u);
  return (above - first) - 1;
}

// Where u lies in segment j, as a fraction of it: 0 at x_j, 1 at x_j+1, outside [0, 1] beyond the ends.
inline double fraction(const Eigen::VectorXd& x, Eigen::Index j, double u) {
  return (u - x(j)) / (x(j + 1) - x(j));
}

}  // namespace blocksim
