#pragma once
// A scope reduced to what a screen can show: a min/max envelope. The rows are cut into `buckets` runs of
// consecutive rows (bucket b holds rows [b*N/B, (b+1)*N/B)); each bucket keeps two points per column, its
// exact minimum and its exact maximum in the order they occur, drawn at the bucket's first and last time. So
// every peak is still there, and nothing between a bucket's extremes is. A scope of at most 2*B rows is kept
// whole. All columns of a scope share the reduced time axis.
#include <cstddef>
#include <utility>
#include <vector>

#include "util/csv_table.hpp"

namespace blocksim::inspect {

// What a 4K screen shows: one bucket per pixel of its 3840 columns.
constexpr std::size_t kDefaultResolution = 3840;

struct Envelope {
  std::vector<double> t;                     // the kept times (2 per bucket, or every row)
  std::vector<std::vector<double>> columns;  // per data column (the table's but time), as long as t
  bool reduced = false;                      // false: every row is kept
  std::size_t buckets = 0;                   // when reduced
};

// The first and one-past-last row of bucket b of `buckets` over `rows` rows.
std::pair<std::size_t, std::size_t> bucket_rows(std::size_t b, std::size_t rows, std::size_t buckets);

// The envelope of every column of `table` but its time column. `resolution` >= 1.
Envelope envelope_of(const Table& table, std::size_t resolution = kDefaultResolution);

// The same of rows [first, last) only: a zoomed window (`blocksim inspect --serve`).
Envelope envelope_of(const Table& table, std::size_t first, std::size_t last, std::size_t resolution);

}  // namespace blocksim::inspect
