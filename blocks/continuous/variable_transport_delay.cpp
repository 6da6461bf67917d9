// Simulink's Variable Transport Delay (its "variable time delay" type): y(t) = u(t - tau(t)) with the delay
// an input, clamped to [0, max_delay], from the same recorded history as transport_delay
// (blocks/continuous/history_buffer.hpp).
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "blocks/continuous/history_buffer.hpp"
#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

// Discrete state: the history ring (HistoryBuffer), recorded at every major step as transport_delay's.
class VariableTransportDelay final : public Block {
 public:
  explicit VariableTransportDelay(const Params& p)
      : max_delay_(p.real("max_delay")),
        buffer_size_(p.integer("buffer_size")),
        interpolate_(p.boolean("interpolate")) {
    const int n = width_fixed_by(p, {"initial_output"});
    add_input("u", n,
              {"signal to delay (no direct feedthrough)", "inherited (or the length of initial_output)"},
              /*feedthrough=*/false);
    add_input("tau", kInherit, {"the delay in s, clamped to [0, max_delay]", "1, or the width of u"});
    add_output("y", n, {"u(t - tau), initial_output while t < tau", "width of u"});
  }

  // y is as wide as u, never as tau (the default would take the widest input): tau may be one number for
  // every element.
  void infer_widths(std::span<const int> in, std::span<int> out) const override {
    const int fixed = output_ports()[0].width;
    out[0] = fixed != kInherit ? fixed : std::max(out[0], in[0]);
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    const int n = out[0];
    require_input_width(p, in[0], n, "initial_output has " + std::to_string(n) + " components");
    if (in[1] != 1 && in[1] != n) {
      p.fail_block(p.block_prefix() + "input tau has width " + std::to_string(in[1]) +
                   " but must be 1 or the width of u (" + std::to_string(n) + ")");
    }
    require_history_fits(p, buffer_size_, n);
    initial_ = broadcast(p, "initial_output", n, "the signal width");
    history_ = HistoryBuffer(buffer_size_, n);
    set_states(0, static_cast<int>(history_.size()));
  }

  void check_period(double /*period*/, const Params& p) const override {
    p.fail_block(p.block_prefix() + "takes no sample_time: it records its input at every major step");
  }

  void initialize(const BlockIo& io) const override { history_.clear(io.z()); }

  void outputs(const BlockIo& io) const override {
    const auto z = io.z();
    const auto tau_in = io.in(1);
    const auto y = io.out(0);
    const bool one_delay = tau_in.size() == 1;
    for (int i = 0; i < static_cast<int>(y.size()); ++i) {
      // std::clamp would pass a NaN delay through as a value in range; max/min keep it NaN, and the output
      // with it, so the run stops at the block that made it.
      const double raw = tau_in[one_delay ? 0 : static_cast<size_t>(i)];
      const double tau = std::isnan(raw) ? raw : std::min(std::max(raw, 0.0), max_delay_);
      const double tol = history_time_tolerance(io.t, tau), s = io.t - tau;
      if (s < -tol) {
        y[static_cast<size_t>(i)] = initial_(i);
        continue;
      }
      const HistoryBuffer::Reading r = history_.find(z, s, tol, interpolate_, io.t_major < io.t);
      y[static_cast<size_t>(i)] = delayed_output(history_, io, r, i, initial_(i), tau);
    }
  }

  void update(const BlockIo& io) const override { history_.record(io.z(), io.t, io.in(0)); }

 private:
  double max_delay_;
  int buffer_size_;
  bool interpolate_;
  Eigen::VectorXd initial_;
  HistoryBuffer history_;
};

}  // namespace

BlockInfo variable_transport_delay_info() {
  return {.type = "variable_transport_delay",
          .doc = R"(Variable Transport Delay, as Simulink's with the delay type "variable time delay":
              y(t) = u(t - tau(t)), initial_output while t - tau(t) < 0, with the delay the input tau (one
              number, or one per element) clamped to [0, max_delay]: a negative tau delays by 0 and one
              above max_delay by max_delay. The input history and its reading are transport_delay's (a
              ring of buffer_size (t, u) points recorded at every major step, linear interpolation, the
              newest point held where t - tau lies past the last major step, so tau = 0 gives the input
              of the previous major step), and so is the error when the buffer no longer holds u(t - tau):
              buffer_size must span max_delay (max_delay / step + 2 points). u has no direct
              feedthrough, tau has. The solver's step is not limited (tau is known only as it comes):
              where tau is shorter than a step the newest point is held; set solver.max_step below the
              shortest delay to avoid that. Where t - tau(t) crosses 0 the output jumps from
              initial_output to u(0) at the step that sees it (no located event). Simulink's "variable
              transport delay" type (the delay of a flow, from an integral) is not provided.)",
          .params = {param("max_delay", ParamType::Real, "10", "longest delay in s (>= 0), tau clamped to it")
                         .at_least(0),
                     param("initial_output", ParamType::Vector, "0", "output while t < tau"),
                     param("buffer_size", ParamType::Integer, "1024",
                           "points (t, u) of history kept; must span max_delay: max_delay / step + 2")
                         .at_least(2),
                     param("interpolate", ParamType::Bool, "true",
                           "linear interpolation between recorded points (false: the point before)")},
          .sample_time = SampleTime::Continuous,
          .example = "{max_delay: 1, initial_output: 0, buffer_size: 1024}",
          .make = factory<VariableTransportDelay>};
}

}  // namespace blocksim
