#include "blocks/sources/csv_signal.hpp"

#include <filesystem>

#include "logio/log_reader.hpp"
#include "util/column_name.hpp"
#include "util/csv_table.hpp"
#include "util/input_error.hpp"

namespace blocksim {

namespace fs = std::filesystem;

namespace {

// Where a problem with the columns the diagram asks for is reported: the CSV's header, which is what lacks
// them, with a note back to the parameter that named them.
[[noreturn]] void fail_at_header(const Table& table, const Params& p, const std::string& param,
                                 const std::string& message, std::vector<std::string> notes = {}) {
  if (table.header_line == 0)  // a MAT or HDF5 log: no header line to point at, so at the parameter
    throw InputError(p.loc(param),
                     "block '" + p.block_name() + "', parameter '" + param + "': '" + table.file + "': " + message,
                     std::move(notes));
  notes.push_back("asked for by parameter '" + param + "' of block '" + p.block_name() + "' at " +
                  to_string(p.loc(param)));
  throw InputError({table.file, table.header_line, 1}, message, std::move(notes));
}

// The data columns: those `columns` names (each found as Table::find does: exactly, or without its unit),
// else every column but time.
std::vector<std::size_t> data_columns(const Table& table, const Params& p) {
  std::vector<std::size_t> out;
  if (!p.has("columns")) {
    for (std::size_t c = 0; c < table.columns(); ++c)
      if (c != table.time_index) out.push_back(c);
    if (out.empty())
      fail_at_header(table, p, "time_column",
                     "the header has no column besides the time column '" + table.names[table.time_index] +
                         "': add a column of values");
    return out;
  }
  const std::vector<std::string> wanted = p.strings("columns");
  if (wanted.empty()) p.fail("columns", "names no column (leave it out to read every column but time)");
  for (const std::string& name : wanted) {
    if (const auto c = table.find(name)) {
      out.push_back(*c);
      continue;
    }
    // Suggested by the header without its unit too: `postion` finds `position[rad]`.
    std::vector<std::string> candidates = table.names;
    for (const auto& n : table.names) candidates.push_back(split_unit(n).name);
    std::vector<std::string> notes;
    const std::string guess = closest_match(name, candidates);
    if (!guess.empty()) notes.push_back("did you mean '" + guess + "'?");
    std::string all;
    for (const auto& n : table.names) all += (all.empty() ? "" : ", ") + n;
    notes.push_back("the columns are: " + all);
    fail_at_header(table, p, "columns", "no column '" + name + "' in the header", std::move(notes));
  }
  return out;
}

CsvSignal build_signal(const Table& table, const Params& p) {
  CsvSignal s;
  s.file = table.file;
  const std::vector<std::size_t> cols = data_columns(table, p);
  for (std::size_t c : cols) s.columns.push_back(table.names[c]);
  s.width = static_cast<int>(cols.size());
  if (table.rows == 0) {
    if (table.header_line == 0)
      p.fail("file", "'" + table.file + "' holds no rows: give at least one (one row is a constant signal)");
    throw InputError({table.file, table.header_line, 1},
                     "the header is not followed by any row: give at least one row of values (one row is a "
                     "constant signal)");
  }
  const auto t = table.time();
  // One knot per distinct time; rows at one time give the knot its left (first row) and right (last row)
  // values. The parser already refused a time that decreases.
  std::vector<double> times;
  for (std::size_t r = 0; r < table.rows;) {
    std::size_t last = r;
    while (last + 1 < table.rows && t[last + 1] == t[r]) ++last;
    times.push_back(t[r]);
    for (std::size_t c : cols) s.left.push_back(table.column(c)[r]);
    for (std::size_t c : cols) s.right.push_back(table.column(c)[last]);
    r = last + 1;
  }
  s.times = Eigen::Map<const Eigen::VectorXd>(times.data(), static_cast<Eigen::Index>(times.size()));
  return s;
}

}  // namespace

std::shared_ptr<const CsvSignal> load_csv_signal(const Params& p) {
  const std::string path = p.path("file");
  std::error_code ec;
  if (!fs::exists(path, ec))
    p.fail("file", "no file '" + path + "' (a path relative to the diagram's folder)");
  if (fs::is_directory(path, ec)) p.fail("file", "'" + path + "' is a directory, expected a CSV file");
  CsvOptions options;
  options.time_column = p.string("time_column");
  if (options.time_column.empty()) p.fail("time_column", "must name the column that holds time");
  // A MAT or HDF5 scope log holds its time apart from its values: the table's column "t".
  if (log_format_of(path) != LogFormat::Csv && options.time_column != "t")
    p.fail("time_column", "is '" + options.time_column + "', but the time of a ." +
                              log_format_name(log_format_of(path)) +
                              " scope log is its column 't': leave time_column out");
  options.time_first = false;
  options.finite = true;
  // The key folds in what selects the values, so two blocks that read different columns of one file each
  // get their own signal; the parsed table itself is not kept.
  const fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
  std::string key = "csv_signal:" + (ec ? path : canonical.string()) + "\n" + options.time_column;
  if (p.has("columns"))
    for (const auto& c : p.strings("columns")) key += "\n" + c;
  return p.cache().get_or_load<CsvSignal>(key, [&] {
    if (log_format_of(path) == LogFormat::Csv)
      return std::make_shared<const CsvSignal>(build_signal(read_csv_table(path, options), p));
    // A binary log has no lines to point at: its errors are the diagram's, at `file`.
    Table table;
    try {
      table = read_log_table(path, options);
    } catch (const InputError& e) {
      p.fail("file", "'" + path + "': " + e.what());
    }
    return std::make_shared<const CsvSignal>(build_signal(table, p));
  });
}

}  // namespace blocksim
