#pragma once
// Operating points where the states stand still (`blocksim trim`): Newton's method on the diagram function
// of design/linearize.hpp, with its Jacobian (the blocks' partials, or central differences).
#include <string>
#include <vector>

#include "design/linearize.hpp"

namespace blocksim::design {

struct TrimOptions {
  std::vector<std::string> fix;   // block.port[=i]=VALUE[,VALUE…]: the output held at these values
  std::vector<std::string> free;  // block.x[i] / block.z[i] / block (its states): only these states move;
                                  // block.port[i]: a signal whose value is found too
  double at = -1;                 // start from the state at this time of a simulation (default: t = 0)
  double tol = 1e-10;             // converged when every residual is below tol * (1 + its scale)
  int max_iterations = 50;
  double step = 1e-6;
};

struct TrimResult {
  OperatingPoint op;
  int iterations = 0;
  double residual = 0;  // the largest at the end
  std::string method;
};

// Throws InputError for a --fix or --free that names nothing, std::runtime_error naming the largest
// residual when Newton's method does not converge.
TrimResult trim(std::shared_ptr<const Diagram> d, const TrimOptions& o);

}  // namespace blocksim::design
