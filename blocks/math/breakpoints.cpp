#include "blocks/math/breakpoints.hpp"

namespace blocksim {

Eigen::VectorXd read_breakpoints(const Params& p, const std::string& name) {
  Eigen::VectorXd x = p.vector(name);
  if (x.size() < 2) p.fail(name, "needs at least two breakpoints");
  for (Eigen::Index i = 1; i < x.size(); ++i) {
    if (!(x(i) > x(i - 1))) {
      p.fail(name, "must be strictly increasing (breakpoint " + std::to_string(i + 1) +
                       " is not above the one before it)");
    }
  }
  return x;
}

}  // namespace blocksim
