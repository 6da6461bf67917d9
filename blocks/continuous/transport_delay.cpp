// Simulink's Transport Delay: y(t) = u(t - delay) for t >= delay, initial_output before, from the input's
// history recorded at every major step (blocks/continuous/history_buffer.hpp).
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "blocks/continuous/history_buffer.hpp"
#include "blocks/math/broadcast.hpp"

namespace blocksim {

namespace {

// Discrete state: the history ring (HistoryBuffer). With no sample_time and no continuous states, the
// engine calls update() at every major step, after every block's outputs: the point recorded at t_k is the
// input of the major step at t_k.
class TransportDelay final : public Block {
 public:
  explicit TransportDelay(const Params& p)
      : buffer_size_(p.integer("buffer_size")), interpolate_(p.boolean("interpolate")) {
    const int n = width_fixed_by(p, {"delay", "initial_output"});
    add_input("u", n, {"signal to delay (no direct feedthrough)", "inherited (or the length of delay)"},
              /*feedthrough=*/false);
    add_output("y", n, {"u(t - delay), initial_output while t < delay", "width of u"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    const int n = out[0];
    require_input_width(p, in[0], n, "delay and initial_output have " + std::to_string(n) + " components");
    require_history_fits(p, buffer_size_, n);
    delay_ = broadcast(p, "delay", n, "the signal width");
    initial_ = broadcast(p, "initial_output", n, "the signal width");
    history_ = HistoryBuffer(buffer_size_, n);
    set_states(0, static_cast<int>(history_.size()));
  }

  // Its history is a record of every major step; at a sample rate it would be another block (delay).
  void check_period(double /*period*/, const Params& p) const override {
    p.fail_block(p.block_prefix() +
                 "takes no sample_time: it records its input at every major step (for a delay of whole "
                 "sample periods use delay with samples)");
  }

  void initialize(const BlockIo& io) const override { history_.clear(io.z()); }

  void outputs(const BlockIo& io) const override {
    const auto z = io.z();
    const auto y = io.out(0);
    HistoryBuffer::Reading r;
    for (int i = 0; i < static_cast<int>(y.size()); ++i) {
      const double tau = delay_(i);
      const double tol = history_time_tolerance(io.t, tau), s = io.t - tau;
      // t = delay exactly is the edge from initial_output to u(0): a major step there takes u(0), a solver
      // stage at the end of the step that lands on it the value before the edge (as step sources read
      // t_major), so that the output is smooth inside every step.
      if (s < -tol || (s <= tol && io.t_major < io.t)) {
        y[static_cast<size_t>(i)] = initial_(i);
        continue;
      }
      if (i == 0 || tau != delay_(i - 1)) r = history_.find(z, s, tol, interpolate_, io.t_major < io.t);
      y[static_cast<size_t>(i)] = delayed_output(history_, io, r, i, initial_(i), delay_.maxCoeff());
    }
  }

  void update(const BlockIo& io) const override { history_.record(io.z(), io.t, io.in(0)); }

  // The edge from initial_output to u(0) at each delay, once per distinct delay (a wide signal with one
  // delay is one breakpoint). Once per run: the copy allocates there, not per step.
  void breakpoints(double t_end, std::vector<double>& times) const override {
    std::vector<double> distinct(delay_.begin(), delay_.end());
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    for (double tau : distinct) {
      if (tau > 0 && tau <= t_end) times.push_back(tau);
    }
  }

  // No step longer than the shortest nonzero delay: every solver stage then reads t - delay at or before
  // the last major step, inside the recorded history, never the held newest point.
  double max_step() const override {
    double shortest = 0;
    for (double tau : delay_) {
      if (tau > 0) shortest = shortest > 0 ? std::min(shortest, tau) : tau;
    }
    return shortest;
  }

 private:
  int buffer_size_;
  bool interpolate_;
  Eigen::VectorXd delay_, initial_;
  HistoryBuffer history_;
};

}  // namespace

BlockInfo transport_delay_info() {
  return {.type = "transport_delay",
          .doc = R"(Transport Delay, as Simulink's: y(t) = u(t - delay) for t >= delay, initial_output
              before (a jump at t = delay, a breakpoint every solver lands on). delay: one number, or one
              per element. The input is recorded at every major step as a (t, u) point in a ring buffer of
              buffer_size points in the discrete state (buffer_size (1 + width) + 3 doubles, fixed for
              the run: nothing grows), and read back at t - delay by linear interpolation between the two
              points around it (interpolate: false holds the point at or before it). No direct
              feedthrough, so a delay in a feedback loop is no algebraic loop. Under euler and rk4 a
              delay that is a whole number of steps reads a recorded point, so y is the input of that
              step to the bit. Under dopri5, bdf and adams no step is longer than the shortest nonzero
              delay (it joins solver.max_step), so every solver stage reads inside the recorded history;
              the error is then that of linear interpolation, h^2/8 max|u''| over steps h. Where t - delay
              lies past the last major step (a delay shorter than dt under euler and rk4, or 0) the
              newest point is held: delay 0 is memory's output, the input of the previous major step. The
              buffer must span the delay: at least delay/h + 2 points for steps h; a run that needs a
              point already overwritten stops with an error naming the block, the time and the
              buffer_size that would do. Refuses a sample_time (delay is the sampled one).)",
          .params = {param("delay", ParamType::Vector, "1", "time delay in s (>= 0), one or one per element")
                         .at_least(0),
                     param("initial_output", ParamType::Vector, "0", "output while t < delay"),
                     param("buffer_size", ParamType::Integer, "1024",
                           "points (t, u) of history kept; must span the delay: delay / step + 2")
                         .at_least(2),
                     param("interpolate", ParamType::Bool, "true",
                           "linear interpolation between recorded points (false: the point before)")},
          .sample_time = SampleTime::Continuous,
          .example = "{delay: 0.35, initial_output: 0, buffer_size: 1024}",
          .make = factory<TransportDelay>};
}

}  // namespace blocksim
