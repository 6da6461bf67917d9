#pragma once
// The input history of the transport delays (transport_delay, variable_transport_delay): one (t, u) point
// recorded at every major step into the block's discrete state, used as a ring buffer, and read back at an
// earlier time s = t - delay by linear interpolation between the two points around s. One algorithm, one
// place, for both blocks.
#include <cstddef>
#include <cstdint>
#include <span>

namespace blocksim {

class BlockIo;
class Params;

// Layout of the discrete state z (size() doubles): z[0] the slot the next point goes to, z[1] how many points
// are kept, z[2] 1 once a point was overwritten (0 before), then `capacity` slots of 1 + width doubles each:
// t, u_1 … u_width. Counters as doubles in z, so that a reset Context (Block::initialize) restarts the ring;
// they are exact, never above capacity < 2^53. The buffer object holds only the two sizes: everything that
// changes is in z, so one block serves any number of runs.
class HistoryBuffer {
 public:
  // Where a time s falls in the history.
  enum class Where : std::uint8_t {
    Before,    // before the first point ever recorded (none was overwritten): nothing was recorded then
    Lost,      // before the oldest point kept, after older ones were overwritten: the buffer is too small
    Recorded,  // inside the history, or past its newest point (which is then held)
  };
  // The two points around s (offsets of their slots in z) and the weight of the later one.
  struct Reading {
    Where where = Where::Before;
    std::ptrdiff_t a = 0, b = 0;
    double w = 0;
  };

  HistoryBuffer() = default;
  HistoryBuffer(int capacity, int width) : capacity_(capacity), width_(width) {}

  int capacity() const { return capacity_; }
  // The number of discrete states the history takes: 3 + capacity (1 + width).
  std::ptrdiff_t size() const { return kHeader + static_cast<std::ptrdiff_t>(capacity_) * (1 + width_); }

  void clear(std::span<double> z) const;
  // Appends (t, u), overwriting the oldest point when the buffer is full. A point at the time of the newest
  // one (another major step at the same instant: an event's right limit) replaces it, so the times stay
  // strictly increasing and a cascade of events at one instant takes one slot.
  void record(std::span<double> z, double t, std::span<const double> u) const;
  // Where s falls. Times within `tol` of a recorded point read that point exactly (t - delay computed in
  // floating point misses a recorded step time by an ulp or two). interpolate: linear between the points
  // around s; false: the point at or before s (held), or with `left_limit` (a solver stage, whose step must
  // see the held value up to its end) the point before one that s lands on. Past the newest point: the
  // newest, held.
  Reading find(std::span<const double> z, double s, double tol, bool interpolate, bool left_limit) const;
  // Component i of the input at the reading (Recorded only): (1 - w) u_a + w u_b, which is u_a or u_b to the
  // bit at w = 0 or 1.
  double value(std::span<const double> z, const Reading& r, int i) const {
    const double ua = z[static_cast<size_t>(r.a + 1 + i)];
    if (r.w == 0) return ua;
    return (1 - r.w) * ua + r.w * z[static_cast<size_t>(r.b + 1 + i)];
  }
  // How many points would keep `span` seconds of history at the mean spacing of the points kept now (for
  // the message when a run runs out of history): ceil(span / spacing) + 1, the points a span of that many
  // steps touches at the stages of the step after it.
  double points_needed(std::span<const double> z, double span) const;

 private:
  static constexpr std::ptrdiff_t kHeader = 3;
  // Offset in z of the k-th oldest point kept, from the oldest one's slot.
  std::ptrdiff_t offset(std::ptrdiff_t oldest, std::ptrdiff_t k) const {
    return kHeader + ((oldest + k) % capacity_) * (1 + width_);
  }
  int capacity_ = 0;
  int width_ = 0;
};

// The tolerance within which t - delay lands on a recorded time: a few ulps of the numbers subtracted.
double history_time_tolerance(double t, double delay);

// The fault both blocks report when t - delay is older than the oldest point kept (BlockIo::fault; "{}" is
// the number of points needed).
inline constexpr const char* kHistoryLost =
    "needs its input from longer ago than its buffer keeps (raise buffer_size to at least {})";

// Refuses, at the parameter buffer_size, a history of more than 1e7 doubles: a history that long is almost
// surely a unit mistake (a delay in ms written as s, a buffer size in bytes) and would make the Context
// itself a memory problem.
void require_history_fits(const Params& p, int buffer_size, int width);

// Element i of a delayed output from the reading r of the history z: `initial` before anything was recorded,
// the recorded value inside the history, and NaN with the kHistoryLost fault (the points needed to span
// `span` seconds) when the point was overwritten.
double delayed_output(const HistoryBuffer& history, const BlockIo& io, const HistoryBuffer::Reading& r, int i,
                      double initial, double span);

}  // namespace blocksim
