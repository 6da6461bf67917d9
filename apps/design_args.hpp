#pragma once
// The options `linearize`, `bode` and `margins` share: the diagram, the points, the operating point.
#include <memory>
#include <string>
#include <vector>

#include "apps/cli_common.hpp"
#include "design/linearize.hpp"

namespace blocksim::apps {

struct LinearizeArgs {
  DiagramArgs diagram;
  design::LinearizeOptions o;
  std::string loop;  // --loop P: --in P --out P --open P, and L = -T (negative feedback)
};

void add_linearize_options(CLI::App& cmd, LinearizeArgs& a, bool loop);
// The model between the points at the operating point; `sign` -1 when --loop asked for L = -T.
design::LinearModel linear_model(LinearizeArgs a, double& sign);

}  // namespace blocksim::apps
