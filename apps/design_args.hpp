#pragma once
// The options `linearize`, `bode`, `margins` and `step` share: the diagram, the points, the operating point.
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
  bool continuous = false;  // --continuous: a sampled model's continuous equivalent (design/sampling.hpp)
};

void add_linearize_options(CLI::App& cmd, LinearizeArgs& a, bool loop);
// The diagram as f(x, u) between the points (--loop: in, out and open there, `sign` -1).
std::unique_ptr<design::DiagramFunction> diagram_function(LinearizeArgs a, double& sign);
// The model between the points at the operating point; `sign` -1 when --loop asked for L = -T.
design::LinearModel linear_model(LinearizeArgs a, double& sign);

// bode and margins: one input and one output element, else an InputError naming the counts.
void check_siso(const design::LinearModel& m, const std::string& command);
// --w-min and --w-max, where not given (0) from design::default_range; above the Nyquist frequency of a
// sampled model, or empty: an InputError.
void frequency_range(const design::LinearModel& m, double& w_min, double& w_max);

}  // namespace blocksim::apps
