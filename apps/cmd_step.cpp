// blocksim step DIAGRAM --in P… --out P… [--open P…] [--amplitude A] [--t-end T] [--points N] [--csv FILE]
// [-o FILE.png]: the linear model's step response beside the diagram's own (design/step.hpp), as CSV and as a
// picture through gnuplot.
#include <sstream>

#include "analysis/plot_script.hpp"
#include "apps/commands.hpp"
#include "apps/design_args.hpp"
#include "design/step.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

void add_step_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("step", "Step response of the linearised diagram beside the diagram's own");
  auto a = std::make_shared<LinearizeArgs>();
  auto amplitude = std::make_shared<double>(1.0), t_end = std::make_shared<double>(1.0);
  auto points = std::make_shared<int>(501);
  auto out = std::make_shared<ResponseOutput>();
  add_linearize_options(*cmd, *a, false);
  cmd->add_option("--amplitude", *amplitude, "Size of the step in every --in element (default 1)");
  cmd->add_option("--t-end", *t_end, "Length of the response, s (default 1)");
  cmd->add_option("--points", *points, "Times from 0 to --t-end (continuous; default 501)")->check(CLI::Range(2, 10000000));
  add_response_output_options(*cmd, *out, "t and, per output, its linear and nonlinear deviation");
  cmd->callback([=, &status] {
    status = guarded([&] {
      double sign = 1;
      const auto f = diagram_function(*a, sign);
      const design::LinearModel m = f->linearize(f->x0(), Eigen::VectorXd::Zero(f->nu()), false);
      const design::StepData d = design::step_response(*f, m, *amplitude, *t_end, *points);
      std::ostringstream text;
      text.precision(17);
      text << "t";
      for (const auto& y : m.outputs) text << "," << y << " linear," << y << " nonlinear";
      text << "\n";
      for (size_t k = 0; k < d.t.size(); ++k) {
        text << d.t[k];
        for (size_t r = 0; r < d.linear.size(); ++r) text << "," << d.linear[r][k] << "," << d.nonlinear[r][k];
        text << "\n";
      }
      const std::string csv_path = write_response_csv(*out, text.str());
      if (out->png.empty()) return 0;
      analysis::PlotSpec spec;
      spec.output = out->png;
      spec.format = analysis::image_format_for(out->png);
      spec.title = "step of " + format_number(*amplitude) + " in " + m.inputs[0] + (m.inputs.size() > 1 ? " and the others" : "") +
                   ": linear model (dashed) and diagram";
      spec.height = analysis::picture_height(static_cast<int>(m.outputs.size()));
      for (size_t r = 0; r < m.outputs.size(); ++r) {
        analysis::PlotPanel p;
        p.ylabel = "change of " + m.outputs[r];
        if (r + 1 == m.outputs.size()) p.xlabel = "t [s]";
        p.lines.push_back({.file = csv_path, .x_column = 0, .column = 2 + 2 * r, .title = "diagram", .colour = 1});
        p.lines.push_back({.file = csv_path, .x_column = 0, .column = 1 + 2 * r, .title = "linear model", .colour = 2, .dashed = true});
        spec.panels.push_back(p);
      }
      return draw_response(spec);
    });
  });
}

}  // namespace blocksim::apps
