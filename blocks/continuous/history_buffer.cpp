#include "blocks/continuous/history_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "blocks/framework/block.hpp"
#include "blocks/framework/params.hpp"

namespace blocksim {

void require_history_fits(const Params& p, int buffer_size, int width) {
  constexpr double kMaxStored = 1e7;
  if (static_cast<double>(buffer_size) * (1.0 + width) > kMaxStored)
    p.fail("buffer_size", "times the signal width plus one is more than 1e7 stored values");
}

double delayed_output(const HistoryBuffer& history, const BlockIo& io, const HistoryBuffer::Reading& r, int i,
                      double initial, double span) {
  switch (r.where) {
    case HistoryBuffer::Where::Before:  // not running then (a subsystem enabled later)
      return initial;
    case HistoryBuffer::Where::Lost:
      io.fault(kHistoryLost, history.points_needed(io.z(), span));
      return std::numeric_limits<double>::quiet_NaN();
    case HistoryBuffer::Where::Recorded:
      break;
  }
  return history.value(io.z(), r, i);
}

void HistoryBuffer::clear(std::span<double> z) const {
  std::fill(z.begin(), z.end(), 0.0);
}

void HistoryBuffer::record(std::span<double> z, double t, std::span<const double> u) const {
  const auto next = static_cast<std::ptrdiff_t>(z[0]);
  const auto count = static_cast<std::ptrdiff_t>(z[1]);
  std::ptrdiff_t slot = next;
  if (count > 0) {
    const std::ptrdiff_t newest = (next + capacity_ - 1) % capacity_;
    const auto at = static_cast<size_t>(kHeader + newest * (1 + width_));
    if (t <= z[at]) slot = newest;  // the same instant again: its latest value wins
  }
  const auto at = static_cast<size_t>(kHeader + slot * (1 + width_));
  z[at] = t;
  std::copy(u.begin(), u.end(), z.begin() + static_cast<std::ptrdiff_t>(at) + 1);
  if (slot != next) return;
  z[0] = static_cast<double>((next + 1) % capacity_);
  if (count < capacity_)
    z[1] = static_cast<double>(count + 1);
  else
    z[2] = 1;  // the oldest point is gone
}

HistoryBuffer::Reading HistoryBuffer::find(std::span<const double> z, double s, double tol, bool interpolate,
                                           bool left_limit) const {
  const auto count = static_cast<std::ptrdiff_t>(z[1]);
  if (count == 0) return {};
  const std::ptrdiff_t oldest = (static_cast<std::ptrdiff_t>(z[0]) + capacity_ - count) % capacity_;
  const auto time = [&](std::ptrdiff_t k) { return z[static_cast<size_t>(offset(oldest, k))]; };
  if (s < time(0) - tol) return {.where = z[2] != 0 ? Where::Lost : Where::Before};
  // The newest point k with time(k) <= s + tol: bisection over the ring in time order.
  std::ptrdiff_t lo = 0, hi = count - 1;
  if (time(hi) <= s + tol) {
    lo = hi;
  } else {
    while (hi - lo > 1) {  // time(lo) <= s + tol < time(hi)
      const std::ptrdiff_t mid = lo + (hi - lo) / 2;
      (time(mid) <= s + tol ? lo : hi) = mid;
    }
  }
  if (!interpolate) {
    // A held input jumps at its points: a stage at the end of a step whose s lands on one reads the value
    // held before it, as step sources read t_major, so that the stage's step sees no jump inside it.
    if (left_limit && lo > 0 && s <= time(lo) + tol) --lo;
    const std::ptrdiff_t a = offset(oldest, lo);
    return {.where = Where::Recorded, .a = a, .b = a};
  }
  const std::ptrdiff_t a = offset(oldest, lo);
  if (lo == count - 1 || s <= time(lo) + tol) return {.where = Where::Recorded, .a = a, .b = a};
  const std::ptrdiff_t b = offset(oldest, lo + 1);
  const double ta = time(lo), tb = time(lo + 1);  // tb > s + tol: no snapping to b needed
  return {.where = Where::Recorded, .a = a, .b = b, .w = (s - ta) / (tb - ta)};
}

double HistoryBuffer::points_needed(std::span<const double> z, double span) const {
  const auto count = static_cast<std::ptrdiff_t>(z[1]);
  if (count < 2) return static_cast<double>(capacity_) + 1;
  const std::ptrdiff_t oldest = (static_cast<std::ptrdiff_t>(z[0]) + capacity_ - count) % capacity_;
  const double first = z[static_cast<size_t>(offset(oldest, 0))];
  const double last = z[static_cast<size_t>(offset(oldest, count - 1))];
  if (!(last > first)) return static_cast<double>(capacity_) + 1;
  const double spacing = (last - first) / static_cast<double>(count - 1);
  // 1e-9: a span that is a whole number of steps (up to rounding) needs no extra point
  return std::max(static_cast<double>(capacity_) + 1, std::ceil(span / spacing - 1e-9) + 1);
}

double history_time_tolerance(double t, double delay) {
  return 16 * std::numeric_limits<double>::epsilon() * (std::abs(t) + std::abs(delay));
}

}  // namespace blocksim
