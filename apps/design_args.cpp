#include "apps/design_args.hpp"

#include <CLI/CLI.hpp>
#include <numbers>

#include "design/frequency.hpp"
#include "design/sampling.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

void add_linearize_options(CLI::App& cmd, LinearizeArgs& a, bool loop) {
  cmd.add_option("diagram", a.diagram.path, "Diagram file (YAML)")->required();
  cmd.add_option("--in", a.o.in, "Input point block.port or block.port[i]: a signal injected there (repeatable)");
  cmd.add_option("--out", a.o.out, "Output point block.port or block.port[i]: the signal read there (repeatable)");
  cmd.add_option("--open", a.o.open, "Loop opening block.port: its readers see its operating value (plus an --in there)");
  if (loop)
    cmd.add_option("--loop", a.loop, "Loop transfer at block.port: --in, --out and --open there, L = -T (negative feedback)");
  cmd.add_option("--at", a.o.at, "Simulate to T first and linearise at the state reached (default: t = 0)");
  cmd.add_option("--op", a.o.op_file, "Operating-point file (written by blocksim trim)");
  cmd.add_option("--step", a.o.step, "Relative step of central differences (default 1e-6)");
  cmd.add_flag("--differences", a.o.force_differences, "Central differences even where the blocks give partials");
  cmd.add_flag("--continuous", a.continuous,
               "A sampled model's continuous equivalent (inverse zero-order hold) instead of its z-domain model");
  cmd.add_option("--params", a.diagram.params_file, "Parameter file (a tuned best.yaml), before --set");
  cmd.add_option("--set", a.diagram.sets, "Override a parameter: NAME=VALUE or BLOCK.PARAM=VALUE");
}

std::unique_ptr<design::DiagramFunction> diagram_function(LinearizeArgs a, double& sign) {
  sign = 1;
  if (!a.loop.empty()) {
    a.o.in.push_back(a.loop), a.o.out.push_back(a.loop), a.o.open.push_back(a.loop);
    sign = -1;
  }
  auto d = Diagram::load(a.diagram.path, overrides_of(a.diagram));
  return std::make_unique<design::DiagramFunction>(d, a.o, d->solver());
}

design::LinearModel linear_model(LinearizeArgs a, double& sign) {
  const auto f = diagram_function(a, sign);
  design::LinearModel m = f->linearize(f->x0(), Eigen::VectorXd::Zero(f->nu()));
  if (sign < 0) m.C = -m.C, m.D = -m.D;
  if (a.continuous && m.sample_time > 0) m = design::to_continuous(m);
  return m;
}

void check_siso(const design::LinearModel& m, const std::string& command) {
  if (m.inputs.size() != 1 || m.outputs.size() != 1)
    throw InputError({"<command line>", 0, 0}, command + " needs one input and one output element; the points give " +
                                                   std::to_string(m.inputs.size()) + " inputs and " + std::to_string(m.outputs.size()) +
                                                   " outputs (select one with block.port[i])");
}

void frequency_range(const design::LinearModel& m, double& w_min, double& w_max) {
  double lo = 0, hi = 0;
  design::default_range(m, lo, hi);
  if (!(w_min > 0)) w_min = lo;
  if (!(w_max > 0)) w_max = hi;
  const double nyquist = m.sample_time > 0 ? std::numbers::pi / m.sample_time : 0;
  if (nyquist > 0 && w_max > nyquist)
    throw InputError({"<command line>", 0, 0}, "--w-max " + format_number(w_max) + " is above the Nyquist frequency pi/T = " +
                                                   format_number(nyquist) + " rad/s of the sampled model");
  if (!(w_min < w_max))
    throw InputError({"<command line>", 0, 0}, "--w-min " + format_number(w_min) + " must be below --w-max " + format_number(w_max));
}

}  // namespace blocksim::apps
