#include "inspect/envelope.hpp"

#include <cmath>
#include <stdexcept>

namespace blocksim::inspect {

std::pair<std::size_t, std::size_t> bucket_rows(std::size_t b, std::size_t rows, std::size_t buckets) {
  // i * rows stays far below 2^64: a table has fewer than 2^32 rows (a 4 GiB file) and `blocksim inspect`
  // takes at most 2^24 buckets
  const auto edge = [&](std::size_t i) { return i * rows / buckets; };
  return {edge(b), edge(b + 1)};
}

Envelope envelope_of(const Table& table, std::size_t resolution) {
  return envelope_of(table, 0, table.rows, resolution);
}

Envelope envelope_of(const Table& table, std::size_t first, std::size_t last, std::size_t resolution) {
  if (resolution == 0) throw std::invalid_argument("envelope resolution must be at least 1");
  if (first > last || last > table.rows) throw std::invalid_argument("envelope rows out of the table");
  Envelope e;
  const std::size_t n = last - first;
  const auto time = table.time().subspan(first, n);
  std::vector<std::size_t> data_columns;
  for (std::size_t c = 0; c < table.columns(); ++c)
    if (c != table.time_index) data_columns.push_back(c);
  e.columns.resize(data_columns.size());
  if (n <= 2 * resolution) {
    e.t.assign(time.begin(), time.end());
    for (std::size_t k = 0; k < data_columns.size(); ++k) {
      const auto col = table.column(data_columns[k]).subspan(first, n);
      e.columns[k].assign(col.begin(), col.end());
    }
    return e;
  }
  e.reduced = true;
  e.buckets = resolution;
  e.t.reserve(2 * resolution);
  for (std::size_t b = 0; b < resolution; ++b) {
    const auto [lo, hi] = bucket_rows(b, n, resolution);
    e.t.push_back(time[lo]);
    e.t.push_back(time[hi - 1]);
  }
  for (std::size_t k = 0; k < data_columns.size(); ++k) {
    const auto col = table.column(data_columns[k]).subspan(first, n);
    auto& out = e.columns[k];
    out.reserve(2 * resolution);
    for (std::size_t b = 0; b < resolution; ++b) {
      const auto [lo, hi] = bucket_rows(b, n, resolution);
      // NaN (a gap) is neither a minimum nor a maximum; a bucket of gaps stays a gap
      std::size_t imin = hi, imax = hi;
      for (std::size_t r = lo; r < hi; ++r) {
        const double v = col[r];
        if (std::isnan(v)) continue;
        if (imin == hi || v < col[imin]) imin = r;
        if (imax == hi || v > col[imax]) imax = r;
      }
      if (imin == hi) {
        out.push_back(NAN);
        out.push_back(NAN);
      } else if (imin <= imax) {
        out.push_back(col[imin]);
        out.push_back(col[imax]);
      } else {
        out.push_back(col[imax]);
        out.push_back(col[imin]);
      }
    }
  }
  return e;
}

}  // namespace blocksim::inspect
