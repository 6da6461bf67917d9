// The min/max envelope (inspect/envelope.hpp) against the CSV it came from: each bucket's minimum and maximum
// are found again by reading the file's lines directly, and must be the envelope's two values, in the order
// the rows hold them.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>
#include <sstream>

#include "inspect/envelope.hpp"
#include "tests/support/temp_dir.hpp"
#include "util/csv_table.hpp"

namespace blocksim::inspect {
namespace {

using testing::TempDir;

// A scope file: t, a noisy sine, and a column with one spike of one row.
std::string scope_csv(std::size_t rows, std::size_t spike_row) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::ostringstream s;
  s.precision(17);
  s << "t,y[V],spike\n";
  for (std::size_t r = 0; r < rows; ++r) {
    const double t = 1e-3 * static_cast<double>(r);
    s << t << "," << std::sin(t) + noise(rng) << "," << (r == spike_row ? 5.0 : 0.0) << "\n";
  }
  return s.str();
}

// The file's rows, read without the table reader: the reference.
std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(Envelope, BucketsCoverEveryRowOnceInNearlyEqualRuns) {
  for (const std::size_t rows : {7u, 100u, 10001u}) {
    for (const std::size_t buckets : {1u, 3u, 7u}) {
      std::size_t next = 0, smallest = rows, largest = 0;
      for (std::size_t b = 0; b < buckets; ++b) {
        const auto [lo, hi] = bucket_rows(b, rows, buckets);
        EXPECT_EQ(lo, next);
        next = hi;
        smallest = std::min(smallest, hi - lo);
        largest = std::max(largest, hi - lo);
      }
      EXPECT_EQ(next, rows);
      EXPECT_LE(largest - smallest, 1u) << rows << " rows in " << buckets << " buckets";
    }
  }
}

TEST(Envelope, KeepsEachBucketsExactMinimumAndMaximumInTimeOrder) {
  TempDir dir;
  const std::size_t n = 100003, resolution = 997, spike = 54321;
  const std::string text = scope_csv(n, spike);
  const Table table = read_csv_table(dir.write("scope.csv", text));
  const Envelope e = envelope_of(table, resolution);
  ASSERT_TRUE(e.reduced);
  ASSERT_EQ(e.t.size(), 2 * resolution);
  ASSERT_EQ(e.columns.size(), 2u);
  const auto ref = rows_of(text);
  ASSERT_EQ(ref.size(), n);
  bool spike_seen = false;
  for (std::size_t b = 0; b < resolution; ++b) {
    const auto [lo, hi] = bucket_rows(b, n, resolution);
    EXPECT_EQ(e.t[2 * b], ref[lo][0]);
    EXPECT_EQ(e.t[2 * b + 1], ref[hi - 1][0]);
    for (std::size_t c = 0; c < 2; ++c) {
      std::size_t imin = lo, imax = lo;
      for (std::size_t r = lo; r < hi; ++r) {
        if (ref[r][c + 1] < ref[imin][c + 1]) imin = r;
        if (ref[r][c + 1] > ref[imax][c + 1]) imax = r;
      }
      const double first = imin <= imax ? ref[imin][c + 1] : ref[imax][c + 1];
      const double second = imin <= imax ? ref[imax][c + 1] : ref[imin][c + 1];
      EXPECT_EQ(e.columns[c][2 * b], first) << "bucket " << b << " column " << c;
      EXPECT_EQ(e.columns[c][2 * b + 1], second) << "bucket " << b << " column " << c;
    }
    if (lo <= spike && spike < hi) {
      spike_seen = true;
      EXPECT_EQ(std::max(e.columns[1][2 * b], e.columns[1][2 * b + 1]), 5.0);
    }
  }
  EXPECT_TRUE(spike_seen);
}

TEST(Envelope, KeepsAShortScopeWhole) {
  TempDir dir;
  const std::string text = scope_csv(200, 3);
  const Table table = read_csv_table(dir.write("scope.csv", text));
  const Envelope e = envelope_of(table, 100);  // 200 rows = 2 per bucket: nothing to gain
  EXPECT_FALSE(e.reduced);
  const auto ref = rows_of(text);
  ASSERT_EQ(e.t.size(), 200u);
  for (std::size_t r = 0; r < 200; ++r) {
    EXPECT_EQ(e.t[r], ref[r][0]);
    EXPECT_EQ(e.columns[0][r], ref[r][1]);
  }
}

TEST(Envelope, AGapIsNeitherMinimumNorMaximum) {
  const std::string text = "t,y\n0,1\n1,nan\n2,-3\n3,nan\n4,nan\n5,nan\n";
  const Table table = parse_csv_table(text, "gap.csv");
  const Envelope e = envelope_of(table, 2);  // buckets of rows 0-2 and 3-5
  ASSERT_TRUE(e.reduced);
  ASSERT_EQ(e.columns[0].size(), 4u);
  EXPECT_EQ(e.columns[0][0], 1.0);
  EXPECT_EQ(e.columns[0][1], -3.0);  // the maximum came first
  EXPECT_TRUE(std::isnan(e.columns[0][2]));
  EXPECT_TRUE(std::isnan(e.columns[0][3]));
}

}  // namespace
}  // namespace blocksim::inspect
