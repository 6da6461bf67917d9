// Simulink's PID Controller for a general loop: setpoint r and measurement y in, control u out, element-wise.
// Continuous (the solver integrates its states) or, with a sample_time, discrete through its own difference
// equations in z; output limits with Simulink's clamping or back-calculation anti-windup.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "blocks/math/band.hpp"
#include "blocks/math/broadcast.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using band::kAbove;
using band::kBelow;

enum class Form { Parallel, Ideal };
enum class Method { ForwardEuler, BackwardEuler, Trapezoidal };
enum class AntiWindup { None, Clamping, BackCalculation };

// The index of the string parameter `name` in `names`, or an InputError at it listing them (with a "did you
// mean" when one is close).
size_t choice(const Params& p, const std::string& name, const std::vector<std::string>& names) {
  const std::string& s = p.string(name);
  for (size_t i = 0; i < names.size(); ++i) {
    if (s == names[i]) return i;
  }
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  try {
    p.fail(name, "must be " + list + ", not '" + s + "'");
  } catch (InputError& err) {
    const std::string guess = closest_match(s, names);
    if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
    throw;
  }
}

const std::vector<std::string> kMethods = {"forward_euler", "backward_euler", "trapezoidal"};

// The share of the present sample's input that a discrete integrator's output holds: its output is
// s[k] + beta T w[k] with s[k+1] = s[k] + T w[k], which is T/(z-1) (forward Euler, beta = 0), T z/(z-1)
// (backward Euler, 1) and T/2 (z+1)/(z-1) (trapezoidal, 1/2).
double present_share(Method m) {
  return m == Method::ForwardEuler ? 0.0 : m == Method::BackwardEuler ? 1.0 : 0.5;
}

// Per element i (n = the signal width), with e = r - y, the proportional input b r - y and the derivative
// input v = c r - y, and K = 1, Pin = P (parallel) or K = P, Pin = 1 (ideal):
//   u_unsat = K (Pin (b r - y) + xi + fd),  u = min(max(u_unsat, u_min), u_max)
// xi is the integrator's output (its input w = I e plus anti-windup), fd = N (D v - xf) the filtered
// derivative, xf the output of the filter's integrator, whose input is fd: fd = D N s/(s + N) v. Both states
// carry their gain (Simulink's layout), so x0_i and x0_d are the integrator outputs at t = 0.
//
// Continuous: states x[0..n) xi, x[n..2n) xf; xi' = w, xf' = fd.
// Discrete (sample_time T): states z[0..n) si, z[n..2n) sf, each integrator as in present_share() with
// beta for integrator_method and gamma for filter_method:
//   xi[k] = si[k] + beta T w[k],                      si[k+1] = si[k] + T w[k]
//   fd[k] = N (D v[k] - sf[k] - gamma T fd[k])  =>  fd[k] = N (D v[k] - sf[k]) / (1 + gamma N T),
//   sf[k+1] = sf[k] + T fd[k]
// which is D N / (1 + N alpha(z)) with alpha(z) = T/(z-1), T z/(z-1) or T/2 (z+1)/(z-1). The filter's pole
// is 1 - N T / (1 + gamma N T): 1 - N T for forward Euler (stable only for N T < 2), 1/(1 + N T) and
// (1 - N T/2)/(1 + N T/2) for the other two (stable for every N T > 0).
//
// Both state sets are declared whatever the sample time, because finalize() cannot know it (BlockIo::period
// is the first place the block learns T): a continuous run never updates z, a discrete one keeps x still
// (derivatives() gives 0 there, so the engine's forward Euler of x at the hits moves nothing).
class PidController final : public Block {
 public:
  explicit PidController(const Params& p)
      : form_(static_cast<Form>(choice(p, "form", {"parallel", "ideal"}))),
        integrator_(static_cast<Method>(choice(p, "integrator_method", kMethods))),
        filter_(static_cast<Method>(choice(p, "filter_method", kMethods))),
        anti_windup_(
            static_cast<AntiWindup>(choice(p, "anti_windup", {"none", "clamping", "back_calculation"}))) {
    const int w = width_fixed_by(p, {"p", "i", "d", "n", "b", "c", "u_max", "u_min", "kb", "x0_i", "x0_d"});
    add_input("setpoint", w, {"setpoint r", "inherited (or the length of the per-element parameters)"});
    add_input("measurement", w, {"measured output y of the plant", "width of setpoint"});
    add_output("control", w, {"control u, limited to [u_min, u_max]", "width of setpoint"});
  }

  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override {
    n_ = out[0];
    for (size_t k = 0; k < in.size(); ++k) {
      if (in[k] != n_) {
        p.fail_block(p.block_prefix() + "input '" + input_ports()[k].name + "' has width " +
                     std::to_string(in[k]) + " but the controller is " + std::to_string(n_) +
                     " wide (setpoint and measurement must have the same width)");
      }
    }
    const std::string what = "the signal width";
    p_ = broadcast(p, "p", n_, what), i_ = broadcast(p, "i", n_, what), d_ = broadcast(p, "d", n_, what);
    nf_ = broadcast(p, "n", n_, what), b_ = broadcast(p, "b", n_, what), c_ = broadcast(p, "c", n_, what);
    kb_ = broadcast(p, "kb", n_, what);
    x0i_ = broadcast(p, "x0_i", n_, what), x0d_ = broadcast(p, "x0_d", n_, what);
    umin_ = broadcast_or(p, "u_min", n_, -kInf, what);
    umax_ = broadcast_or(p, "u_max", n_, kInf, what);
    for (int k = 0; k < n_; ++k) {
      if (!(nf_(k) > 0)) p.fail("n", "must be > 0 (the derivative filter's corner N in rad/s)");
    }
    band::require_ordered(p, umin_, umax_, "u_min", "is above u_max");
    limited_ = umin_.array().isFinite().any() || umax_.array().isFinite().any();
    set_states(2 * n_, 2 * n_);
    if (limited_) {
      set_modes(n_);
      set_zero_crossings(std::vector<Crossing>(static_cast<size_t>(2 * n_), Crossing::Either));
    }
  }

  // The two discrete forms that diverge: a forward Euler filter with N T >= 2 (its pole 1 - N T at or past
  // -1) wherever the derivative branch is live, and back-calculation whose tracking loop, while the output is
  // saturated, is si[k+1] = (1 - T Kb K) si[k] + ...: T Kb K >= 2 oscillates and grows.
  void check_period(double period, const Params& p) const override {
    for (Eigen::Index k = 0; k < n_; ++k) {
      const bool derivative_live = d_(k) != 0 || x0d_(k) != 0;
      if (filter_ == Method::ForwardEuler && derivative_live && period * nf_(k) >= 2) {
        p.fail("n",
               "N = " + format_number(nf_(k)) + " with sample time T = " + format_number(period) +
                   " gives N T = " + format_number(period * nf_(k)) +
                   " >= 2: the forward Euler derivative filter is unstable (pole 1 - N T); take n < 2/T = " +
                   format_number(2 / period) +
                   ", or filter_method: backward_euler or trapezoidal (stable for every N T)");
      }
      const double loop = period * kb_(k) * gain(k);
      if (anti_windup_ == AntiWindup::BackCalculation && limited_ && loop >= 2) {
        p.fail("kb",
               "kb = " + format_number(kb_(k)) + " with sample time T = " + format_number(period) +
                   " gives T kb" + (form_ == Form::Ideal ? " P" : "") + " = " + format_number(loop) +
                   " >= 2: the back-calculation loop is unstable while the output is saturated; take kb < " +
                   format_number(kb_(k) * 2 / loop));
      }
    }
  }

  void initialize(const BlockIo& io) const override {
    const auto x = io.x_mut(), z = io.z();
    for (int k = 0; k < n_; ++k) {
      const auto i = static_cast<size_t>(k), j = static_cast<size_t>(n_ + k);
      x[i] = z[i] = x0i_(k);
      x[j] = z[j] = x0d_(k);
    }
  }

  void outputs(const BlockIo& io) const override {
    auto u = io.out(0);
    const auto m = io.mode();
    for (size_t i = 0; i < u.size(); ++i) {
      if (io.period > 0) {
        u[i] = sample(io, i).u;
        continue;
      }
      const Continuous s = continuous(io, i);
      // A solver that locates the corners gets u smooth inside a step (the piece held since the last major
      // step); fixed-step solvers clamp at every evaluation, as `saturation` does.
      const double piece = band::piece(s.u_unsat, umin_(ix(i)), umax_(ix(i)));
      if (limited_ && io.major) m[i] = piece;
      u[i] = limit(s.u_unsat, held_piece(io, i, piece), i);
    }
  }

  void derivatives(const BlockIo& io) const override {
    auto xdot = io.xdot();
    if (io.period > 0) {  // discrete: the states are z, x stays as initialized
      std::fill(xdot.begin(), xdot.end(), 0.0);
      return;
    }
    for (size_t i = 0; i < static_cast<size_t>(n_); ++i) {
      const Continuous s = continuous(io, i);
      const double piece = held_piece(io, i, band::piece(s.u_unsat, umin_(ix(i)), umax_(ix(i))));
      const double u = limit(s.u_unsat, piece, i);
      xdot[i] = integrand(s.w, u, s.u_unsat, piece, i);
      xdot[static_cast<size_t>(n_) + i] = s.fd;
    }
  }

  // At each hit, after outputs(): the integrator and the filter state advance one sample.
  void update(const BlockIo& io) const override {
    auto z = io.z();
    for (size_t i = 0; i < static_cast<size_t>(n_); ++i) {
      const Sample s = sample(io, i);
      z[i] += io.period * s.w_next;
      z[static_cast<size_t>(n_) + i] += io.period * s.fd;
    }
  }

  // Per element i: g[2i] = u_unsat - u_min, g[2i+1] = u_unsat - u_max (band::surfaces' rule: a constant 1
  // for an absent limit). The engine reads them only when the block is continuous.
  void zero_crossings(const BlockIo& io, std::span<double> g) const override {
    for (size_t i = 0; i < static_cast<size_t>(n_); ++i) {
      const double uu = continuous(io, i).u_unsat, lo = umin_(ix(i)), hi = umax_(ix(i));
      g[2 * i] = std::isfinite(lo) ? uu - lo : 1.0;
      g[2 * i + 1] = std::isfinite(hi) ? uu - hi : 1.0;
    }
  }

 private:
  static Eigen::Index ix(size_t i) { return static_cast<Eigen::Index>(i); }

  // K: the gain on the whole sum (P in the ideal form), and the proportional gain inside it.
  double gain(Eigen::Index k) const { return form_ == Form::Ideal ? p_(k) : 1.0; }
  double inner_p(Eigen::Index k) const { return form_ == Form::Ideal ? 1.0 : p_(k); }

  // u_unsat from the proportional input, the integrator output and the filtered derivative.
  double unsat(Eigen::Index k, double prop, double xi, double fd) const {
    return gain(k) * (inner_p(k) * prop + xi + fd);
  }

  double held_piece(const BlockIo& io, size_t i, double fresh) const {
    if (!limited_) return band::kInside;
    return io.locates_events && !io.major ? io.mode()[i] : fresh;
  }

  double limit(double u_unsat, double piece, size_t i) const {
    return piece == kBelow ? umin_(ix(i)) : piece == kAbove ? umax_(ix(i)) : u_unsat;
  }

  // Clamping (Simulink's rule): the integrator's input is 0 while the output is saturated and the integral
  // term, moving by K w, would push u further out of the limit.
  bool clamped(double w, double piece, size_t i) const {
    if (anti_windup_ != AntiWindup::Clamping) return false;
    const double push = gain(ix(i)) * w;
    return (piece == kAbove && push > 0) || (piece == kBelow && push < 0);
  }

  // The integrator's input: I e, 0 while clamped, or with back-calculation I e + Kb (u - u_unsat).
  double integrand(double w, double u, double u_unsat, double piece, size_t i) const {
    if (clamped(w, piece, i)) return 0.0;
    if (anti_windup_ == AntiWindup::BackCalculation) return w + kb_(ix(i)) * (u - u_unsat);
    return w;
  }

  struct Continuous {
    double u_unsat, w, fd;
  };
  Continuous continuous(const BlockIo& io, size_t i) const {
    const auto k = ix(i);
    const double r = io.in(0)[i], y = io.in(1)[i];
    const auto x = io.x();
    const double fd = nf_(k) * (d_(k) * (c_(k) * r - y) - x[static_cast<size_t>(n_) + i]);
    return {unsat(k, b_(k) * r - y, x[i], fd), i_(k) * (r - y), fd};
  }

  struct Sample {
    double u, fd, w_next;  // the limited output, fd[k], and the input T multiplies into si[k+1]
  };
  // One hit of element i from the inputs and z. Clamping is decided on the output that integrating would
  // give (xi[k] = si[k] + beta T I e[k]); when clamped, the integrator's input is 0 both in xi[k] and in
  // si[k+1]. Back-calculation's Kb (u - u_unsat) is known only once u[k] is, so it enters si[k+1] alone
  // (forward Euler whatever the integrator method): no algebraic loop through the block's own output.
  Sample sample(const BlockIo& io, size_t i) const {
    const auto k = ix(i);
    const double r = io.in(0)[i], y = io.in(1)[i], T = io.period;
    const auto z = io.z();
    const double si = z[i], sf = z[static_cast<size_t>(n_) + i];
    const double gamma = present_share(filter_), beta = present_share(integrator_);
    const double fd = nf_(k) * (d_(k) * (c_(k) * r - y) - sf) / (1 + gamma * nf_(k) * T);
    const double prop = b_(k) * r - y;
    double w = i_(k) * (r - y);
    double u_unsat = unsat(k, prop, si + beta * T * w, fd);
    if (clamped(w, band::piece(u_unsat, umin_(k), umax_(k)), i)) {
      w = 0;
      u_unsat = unsat(k, prop, si, fd);
    }
    const double u = std::clamp(u_unsat, umin_(k), umax_(k));
    const double w_next = anti_windup_ == AntiWindup::BackCalculation ? w + kb_(k) * (u - u_unsat) : w;
    return {u, fd, w_next};
  }

  Form form_;
  Method integrator_, filter_;
  AntiWindup anti_windup_;
  int n_ = 0;
  bool limited_ = false;
  Eigen::VectorXd p_, i_, d_, nf_, b_, c_, kb_, x0i_, x0d_, umin_, umax_;
};

}  // namespace

BlockInfo pid_controller_info() {
  return {
      .type = "pid_controller",
      .doc =
          R"(Simulink's "PID Controller" for a general loop, element-wise over the width of its inputs (each
          gain one number or one per element). With e = r - y (r: setpoint, y: measurement), form: parallel
          is u = P (b r - y) + I/s e + D N s/(s + N) (c r - y), form: ideal u = P [(b r - y) + I/s e + D N
          s/(s + N) (c r - y)]; setpoint weights b and c (c = 0: the derivative acts on the measurement
          alone, no derivative kick at a setpoint step; c = 1: a step of r gives the kick D N r). The
          integrator's input is I e (its output is the integral term, x0_i at t = 0); the derivative is the
          filter N (D v - xf) with v = c r - y and xf' = N (D v - xf), xf(0) = x0_d (a kick starts from xf =
          0). u is limited to [u_min, u_max] (default none), with zero-crossing surfaces u_unsat - u_min and
          u_unsat - u_max so that a solver that locates events lands on the corners. anti_windup: clamping
          sets the integrator's input to 0 while u is saturated and the integral term would push it further
          out (I e of the sign of the limit, times P in the ideal form); back_calculation integrates I e +
          kb (u - u_unsat). Without a sample_time the solver integrates the states; with sample_time T the
          block is discrete, each integrator per its method (integrator_method for the integral,
          filter_method for the filter): forward_euler T/(z - 1), backward_euler T z/(z - 1), trapezoidal
          T/2 (z + 1)/(z - 1), so the derivative is D N / (1 + N alpha(z)): the integral xi[k] = si[k] +
          beta T w[k], si[k+1] = si[k] + T w[k] (beta 0, 1, 1/2), the derivative fd[k] = N (D v[k] -
          sf[k]) / (1 + gamma N T), sf[k+1] = sf[k] + T fd[k] (gamma likewise). A forward Euler filter needs
          N T < 2 (refused otherwise: take a smaller n or another filter_method), and back-calculation T kb
          K < 2 (K = 1, or P in the ideal form). In discrete back-calculation kb (u - u_unsat) enters
          si[k+1] only,
          and clamping is decided on the output that integrating would give. For a robot joint loop
          (ports ref, q -> tau) see pid.)",
      .params =
          {param("form", ParamType::String, "parallel", "'parallel' or 'ideal' (P multiplies every term)"),
           param("p", ParamType::Vector, "1", "proportional gain P"),
           param("i", ParamType::Vector, "0", "integral gain I (1/s)"),
           param("d", ParamType::Vector, "0", "derivative gain D (s)"),
           param("n", ParamType::Vector, "100", "derivative filter coefficient N (rad/s, > 0): D N s/(s + N)")
               .at_least(0),
           param("b", ParamType::Vector, "1", "setpoint weight of the proportional term"),
           param("c", ParamType::Vector, "1",
                 "setpoint weight of the derivative term (0: derivative on the measurement)"),
           param("u_max", ParamType::Vector, "", "upper output limit (default: none)"),
           param("u_min", ParamType::Vector, "", "lower output limit (default: none; <= u_max)"),
           param("anti_windup", ParamType::String, "none",
                 "with output limits: 'none', 'clamping' or 'back_calculation'"),
           param("kb", ParamType::Vector, "1",
                 "back-calculation gain: the integrator's input gets kb (u - u_unsat)")
               .at_least(0),
           param("x0_i", ParamType::Vector, "0", "initial output of the integrator (the integral term)"),
           param("x0_d", ParamType::Vector, "0", "initial output of the derivative filter's integrator"),
           param("integrator_method", ParamType::String, "forward_euler",
                 "with sample_time: 'forward_euler', 'backward_euler' or 'trapezoidal'"),
           param("filter_method", ParamType::String, "forward_euler",
                 "with sample_time: 'forward_euler' (needs n < 2/T), 'backward_euler' or 'trapezoidal'")},
      .sample_time = SampleTime::ContinuousOrDiscrete,
      .example = "{p: 2, i: 1, d: 0.1, n: 50, u_min: -10, u_max: 10, anti_windup: clamping}",
      .make = factory<PidController>,
  };
}

}  // namespace blocksim
