// blocksim step DIAGRAM --in P… --out P… [--open P…] [--amplitude A] [--t-end T] [--points N] [--csv FILE]
// [-o FILE.png]: the linear model's step response beside the diagram's own (design/step.hpp), as CSV and as a
// picture through gnuplot (response_command.hpp).
#include <memory>

#include "analysis/plot_script.hpp"
#include "apps/commands.hpp"
#include "apps/response_command.hpp"
#include "design/step.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

void add_step_command(CLI::App& app, int& status) {
  auto amplitude = std::make_shared<double>(1.0), t_end = std::make_shared<double>(1.0);
  auto points = std::make_shared<int>(501);
  ResponseCommand c;
  c.name = "step", c.description = "Step response of the linearised diagram beside the diagram's own";
  c.columns = "t and, per output, its linear and nonlinear deviation";
  c.add_options = [=](CLI::App& cmd) {
    cmd.add_option("--amplitude", *amplitude, "Size of the step in every --in element (default 1)");
    cmd.add_option("--t-end", *t_end, "Length of the response, s (default 1)");
    cmd.add_option("--points", *points, "Times from 0 to --t-end (continuous; default 501)")->check(CLI::Range(2, 10000000));
  };
  c.respond = [=](const LinearizeArgs& a) {
    double sign = 1;
    const auto f = diagram_function(a, sign);
    const design::LinearModel m = f->linearize(f->x0(), Eigen::VectorXd::Zero(f->nu()), false);
    design::StepData d = design::step_response(*f, m, *amplitude, *t_end, *points);
    Response r;
    r.names = {"t"};
    r.columns.push_back(std::move(d.t));
    for (size_t k = 0; k < m.outputs.size(); ++k) {
      r.names.push_back(m.outputs[k] + " linear"), r.names.push_back(m.outputs[k] + " nonlinear");
      r.columns.push_back(std::move(d.linear[k])), r.columns.push_back(std::move(d.nonlinear[k]));
    }
    r.picture = [inputs = m.inputs, outputs = m.outputs, amplitude = *amplitude] {
      analysis::PlotSpec spec;
      spec.title = "step of " + format_number(amplitude) + " in " + inputs[0] + (inputs.size() > 1 ? " and the others" : "") +
                   ": linear model (dashed) and diagram";
      spec.height = analysis::picture_height(static_cast<int>(outputs.size()));
      for (size_t k = 0; k < outputs.size(); ++k) {
        analysis::PlotPanel p;
        p.ylabel = "change of " + outputs[k];
        if (k + 1 == outputs.size()) p.xlabel = "t [s]";
        p.lines.push_back({.x_column = 0, .column = 2 + 2 * k, .title = "diagram", .colour = 1});
        p.lines.push_back({.x_column = 0, .column = 1 + 2 * k, .title = "linear model", .colour = 2, .dashed = true});
        spec.panels.push_back(p);
      }
      return spec;
    };
    return r;
  };
  add_response_command(app, status, std::move(c));
}

}  // namespace blocksim::apps
