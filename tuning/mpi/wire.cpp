#include "tuning/mpi/wire.hpp"

namespace blocksim::mpi::wire {

void put(Writer& w, const tuning::PointResult& r) {
  const std::uint8_t flags = (r.ok ? 1 : 0) | (r.stopped ? 2 : 0) | (r.run_failed ? 4 : 0);
  w.put(flags);
  w.put(r.total);
  w.put(std::span<const double>(r.terms));
  w.put(r.error);
}

tuning::PointResult get_result(Reader& in) {
  tuning::PointResult r;
  const auto flags = in.get<std::uint8_t>();
  r.ok = (flags & 1) != 0;
  r.stopped = (flags & 2) != 0;
  r.run_failed = (flags & 4) != 0;
  r.total = in.get<double>();
  r.terms = in.get_doubles();
  r.error = in.get_string();
  return r;
}

}  // namespace blocksim::mpi::wire
