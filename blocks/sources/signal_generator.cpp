// Sine, square, sawtooth or random wave of one amplitude and frequency, as Simulink's Signal Generator.
#include "blocks/framework/registry.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "blocks/sources/counter_rng.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

enum class Wave { Sine, Square, Sawtooth, Random };

Wave wave_of(const Params& p) {
  const std::string& w = p.string("waveform");
  if (w == "sine") return Wave::Sine;
  if (w == "square") return Wave::Square;
  if (w == "sawtooth") return Wave::Sawtooth;
  if (w == "random") return Wave::Random;
  p.fail("waveform", "must be 'sine', 'square', 'sawtooth' or 'random', not '" + w + "'");
}

class SignalGenerator final : public Block {
 public:
  explicit SignalGenerator(const Params& p)
      : wave_(wave_of(p)),
        amplitude_(p.vector("amplitude")),
        frequency_(p.real("frequency")),
        key_(rng_key(static_cast<uint64_t>(p.integer("seed")))),
        block_loc_(p.block_loc()),
        block_name_(p.block_name()) {
    if (amplitude_.size() == 0) p.fail("amplitude", "needs at least one number");
    // The length of the pieces between jumps: half a period of the square wave, a whole one of the
    // sawtooth, `period` of the random wave; 0 where nothing jumps.
    if (wave_ == Wave::Random) {
      piece_ = p.has("period") ? p.real("period") : 0;
      if (!(piece_ > 0)) {
        p.fail(p.has("period") ? "period" : "waveform",
               "random needs period > 0, the time each value is held (for one value per sample hit, give the "
               "block a sample_time and the same period)");
      }
    } else if (p.has("period")) {
      p.fail("period", "is the random waveform's only: the other waves repeat at 1/frequency");
    } else if (frequency_ > 0 && wave_ != Wave::Sine) {
      piece_ = wave_ == Wave::Square ? 0.5 / frequency_ : 1 / frequency_;
    }
    add_output("y", static_cast<int>(amplitude_.size()), {"the wave", "length of amplitude"});
  }

  void outputs(const BlockIo& io) const override {
    auto y = io.out(0);
    for (size_t i = 0; i < y.size(); ++i)
      y[i] = amplitude_(static_cast<Eigen::Index>(i)) * unit(io, i, y.size());
  }

  void breakpoints(double t_end, std::vector<double>& times) const override {
    if (piece_ == 0) return;
    if (t_end / piece_ > kMaxBreakpoints) {
      throw InputError(block_loc_, block_prefix(block_name_) + "signal_generator jumps every " +
                                       format_number(piece_) + " s: more than 1e7 jumps before t_end");
    }
    for (double k = 1; edge(k) <= t_end; ++k) times.push_back(edge(k));
  }

 private:
  // The wave of amplitude 1. The piece a time is in is read from t_major, the start of the major step:
  // every jump is a breakpoint, so a solver stage that lands on the next jump still sees the piece its step
  // started in (the left limit), as pulse does.
  double unit(const BlockIo& io, size_t component, size_t width) const {
    switch (wave_) {
      case Wave::Sine:
        return std::sin(2 * std::numbers::pi * frequency_ * io.t);
      case Wave::Square:
        if (piece_ == 0) return 1;  // frequency 0: the first half period never ends
        return std::fmod(piece_index(io.t_major), 2.0) == 0 ? 1 : -1;
      case Wave::Sawtooth: {
        if (piece_ == 0) return -1;
        const double k = piece_index(io.t_major);
        return 2 * (io.t - edge(k)) / piece_ - 1;
      }
      case Wave::Random: {
        // Component j of piece k is draw k*n + j: independent streams per component.
        const auto k = static_cast<uint64_t>(piece_index(io.t_major));
        return 2 * uniform_draw(key_, k * width + component) - 1;
      }
    }
    return 0;
  }

  // Jump times are computed by this one expression, both here and in piece_index(), so a solver that lands
  // exactly on a breakpoint sees the new piece, bit for bit.
  double edge(double k) const { return k * piece_; }

  // k with edge(k) <= t < edge(k + 1).
  double piece_index(double t) const {
    double k = std::floor(t / piece_);
    if (edge(k + 1) <= t) k += 1;  // floor() may be one off next to an edge
    if (edge(k) > t) k -= 1;
    return k;
  }

  Wave wave_;
  Eigen::VectorXd amplitude_;
  double frequency_;
  double piece_ = 0;
  uint64_t key_;
  SourceLoc block_loc_;
  std::string block_name_;
};

}  // namespace

BlockInfo signal_generator_info() {
  return {
      .type = "signal_generator",
      .doc = R"(Periodic or random wave, as Simulink's Signal Generator, frequency f in Hz. sine:
              amplitude sin(2 pi f t). square: amplitude for t in [k/f, k/f + 1/(2f)), -amplitude in the
              other half of each period (the sign of the sine). sawtooth: rises linearly from -amplitude
              at each t = k/f to +amplitude at the next, then jumps back. random: a new value, uniform in
              (-amplitude, amplitude], every `period` seconds (at t = k period), reproducible from seed;
              for one value per sample hit give the block a sample_time T and period T. Every jump of the
              square, sawtooth and random waves is a solver breakpoint, so solvers land on it exactly.
              amplitude may be a list (one wave per output component, independent draws for random).)",
      .params = {param("waveform", ParamType::String, "sine", "'sine', 'square', 'sawtooth' or 'random'"),
                 param("amplitude", ParamType::Vector, "1", "peak value (a list: one wave per component)"),
                 param("frequency", ParamType::Real, "1", "frequency in Hz (not random)").at_least(0),
                 param("period", ParamType::Real, "", "random only: the time each value is held, in s (> 0)"),
                 param("seed", ParamType::Integer, "0", "random only: the same seed gives the same values")
                     .at_least(0)},
      .sample_time = SampleTime::Continuous,
      .example = "{waveform: square, amplitude: 2, frequency: 0.5}",
      .make = factory<SignalGenerator>};
}

}  // namespace blocksim
