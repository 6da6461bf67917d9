#pragma once
// A signal of time read from a CSV file or a MAT or HDF5 scope log, as the from_file block plays it: knot times
// and the values on either side of each knot. Rows that repeat a time are a jump there (a scope logs an
// event's left and right limits at one t), so a knot has a left value (approached from before it: its first
// row) and a right value (from the knot on: its last row); elsewhere the two are the same row.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "blocks/framework/params.hpp"

namespace blocksim {

struct CsvSignal {
  std::string file;                  // the file as the diagram's path resolved it (for messages)
  std::vector<std::string> columns;  // header names of the data columns, in output order
  int width = 0;                     // number of data columns
  Eigen::VectorXd times;             // knot times, strictly increasing (at least one)
  std::vector<double> left, right;   // row-major, `width` values per knot

  Eigen::Index knots() const { return times.size(); }
  const double* left_at(Eigen::Index k) const { return left.data() + k * width; }
  const double* right_at(Eigen::Index k) const { return right.data() + k * width; }
};

// The signal named by the block parameters `file` (relative to the diagram's folder), `time_column` and
// `columns` (absent: every column but time), read once per diagram through Params::cache(), so that the
// Contexts of a tuning run share it. A file that is not there is an error at `file`; everything wrong inside
// it (no header, no such column, a cell that is not a finite number, a ragged row, time that goes back, no
// rows) is an InputError at the CSV's own FILE:LINE:COL (a MAT or HDF5 log's at the file: it has no lines).
std::shared_ptr<const CsvSignal> load_csv_signal(const Params& p);

}  // namespace blocksim
