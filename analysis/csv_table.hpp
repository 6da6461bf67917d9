#pragma once
// Reading scope CSV files (header `t,<label>,…`, one row of numbers per log time) into a column-major table.
// Every problem is an InputError at FILE:LINE:COL, so the commands can print it in the contract format.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace blocksim::metrics {

struct Table {
  std::string file;                // as the user named it (for messages)
  std::vector<std::string> names;  // header cells; names[0] is the time column "t"
  std::vector<int> header_cols;    // 1-based character column of each header cell
  std::size_t rows = 0;
  std::vector<double> data;  // column-major: column c is data[c*rows, (c+1)*rows)

  std::size_t columns() const { return names.size(); }
  std::span<const double> column(std::size_t c) const { return {data.data() + c * rows, rows}; }
  std::span<const double> time() const { return column(0); }
  // The index of a column named exactly `name`, else of the first whose header without its unit is `name`
  // (so `q1` finds `q1[rad]`).
  std::optional<std::size_t> find(std::string_view name) const;
};

// What the first column must be: a scope file's time, or anything (a convergence log's iteration, a sweep's
// axis: `blocksim plot --x`).
enum class FirstColumn { Time, Any };

// `file` is only used in error locations. Blank lines are skipped; double-quoted cells are allowed (""
// escapes a quote). With FirstColumn::Time the first column must be named `t` (a unit is allowed: `t[s]`)
// and must not decrease.
Table parse_csv_table(std::string_view text, const std::string& file, FirstColumn first = FirstColumn::Time);

// Reads and parses a file; a file that cannot be opened is an InputError at FILE.
Table read_csv_table(const std::string& path, FirstColumn first = FirstColumn::Time);

}  // namespace blocksim::metrics
