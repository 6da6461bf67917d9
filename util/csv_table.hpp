#pragma once
// Reading CSV tables (a scope's file: header `t,<label>,…`, one row of numbers per log time) into a
// column-major table: the one CSV reader of blocksim, used by `metrics`, `plot`, `study` and the `from_file`
// block. Every problem is an InputError at FILE:LINE:COL, so each caller can print it in the contract format.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace blocksim {

struct Table {
  std::string file;                // as the user named it (for messages)
  std::vector<std::string> names;  // header cells (a scope's file: names[0] is the time column "t")
  std::vector<int> header_cols;    // 1-based character column of each header cell
  int header_line = 0;             // 1-based line of the header (blank lines before it are skipped)
  std::size_t time_index = 0;      // of the time column (CsvOptions::time_column; 0 when there is none)
  std::size_t rows = 0;
  std::vector<double> data;  // column-major: column c is data[c*rows, (c+1)*rows)

  std::size_t columns() const { return names.size(); }
  std::span<const double> column(std::size_t c) const { return {data.data() + c * rows, rows}; }
  std::span<const double> time() const { return column(time_index); }
  // The index of a column named exactly `name`, else of the first whose header without its unit is `name`
  // (so `q1` finds `q1[rad]`).
  std::optional<std::size_t> find(std::string_view name) const;
};

// What the rows must be, beyond numbers in as many cells as the header has.
struct CsvOptions {
  // The column holding time, which must be finite and must not decrease (rows at one time are allowed: a
  // scope logs an event's left and right limits at one t). Found by find() (a unit is allowed: `t[s]`).
  // Empty: no time column (a convergence log's iteration, a sweep's axis: `blocksim plot --x`).
  std::string time_column = "t";
  bool time_first = true;  // the time column must be the first one (what a scope writes)
  bool finite = false;     // refuse NaN and Inf in every cell (a gap in a signal that is read back)
};

// What the first column must be: a scope file's time, or anything. Shorthands for CsvOptions.
enum class FirstColumn { Time, Any };
CsvOptions csv_options(FirstColumn first);

// A cell as CSV writes it: in double quotes (a quote doubled) when it holds a comma, a quote or a line break,
// otherwise as it is. Every CSV blocksim writes spells its text cells so, and parse_csv_table reads them back
// (all but a line break, as it reads line by line).
std::string csv_cell(const std::string& text);

// `file` is only used in error locations. Blank lines are skipped; double-quoted cells are allowed (""
// escapes a quote).
Table parse_csv_table(std::string_view text, const std::string& file, const CsvOptions& options);
inline Table parse_csv_table(std::string_view text, const std::string& file,
                             FirstColumn first = FirstColumn::Time) {
  return parse_csv_table(text, file, csv_options(first));
}

// A CSV file of text cells (a metrics table: names and numbers mixed), row by row, blank lines skipped, split
// as parse_csv_table splits its lines. Every row must have as many cells as the first (FILE:LINE:COL).
std::vector<std::vector<std::string>> read_csv_cells(const std::string& path);

// The cells of a file's first non-blank line (its header), reading no further: what kind of CSV a file is.
std::vector<std::string> read_csv_header(const std::string& path);

// Reads and parses a file; a file that cannot be opened is an InputError at FILE.
Table read_csv_table(const std::string& path, const CsvOptions& options);
inline Table read_csv_table(const std::string& path, FirstColumn first = FirstColumn::Time) {
  return read_csv_table(path, csv_options(first));
}

}  // namespace blocksim
