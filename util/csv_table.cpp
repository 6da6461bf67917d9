#include "util/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include <sys/mman.h>

#include "util/column_name.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

struct Cell {
  std::string_view text;  // the cell's characters (a quoted cell's without its quotes, "" as ")
  int col;                // 1-based column of the cell's first character
  size_t quoted;          // index of its unquoted text in the splitter, or npos
};

// Splits lines (without their newline) into cells, quotes following RFC 4180 within a line. The cells view
// the line, or the splitter's own copies of the quoted ones, so they hold until the next split: a table of
// 10^7 rows is read without a string per cell.
class LineSplitter {
 public:
  const std::vector<Cell>& split(std::string_view line, const std::string& file, int line_no) {
    cells_.clear();
    size_t used = 0;
    size_t i = 0;
    while (true) {
      const int col = static_cast<int>(i) + 1;
      if (i < line.size() && line[i] == '"') {
        if (used == unquoted_.size()) unquoted_.emplace_back();
        std::string& text = unquoted_[used];
        text.clear();
        ++i;
        bool closed = false;
        while (i < line.size()) {
          if (line[i] == '"') {
            if (i + 1 < line.size() && line[i + 1] == '"') {
              text += '"';
              i += 2;
              continue;
            }
            closed = true;
            ++i;
            break;
          }
          text += line[i++];
        }
        if (!closed) throw InputError({file, line_no, col}, "unterminated quoted cell");
        if (i < line.size() && line[i] != ',')
          throw InputError({file, line_no, static_cast<int>(i) + 1}, "unexpected text after a quoted cell");
        cells_.push_back({{}, col, used++});
      } else {
        const size_t end = std::min(line.find(',', i), line.size());
        cells_.push_back({line.substr(i, end - i), col, std::string_view::npos});
        i = end;
      }
      if (i >= line.size()) break;
      ++i;  // the comma
    }
    // Only now: unquoted_ may have moved its strings while it grew.
    for (Cell& c : cells_)
      if (c.quoted != std::string_view::npos) c.text = unquoted_[c.quoted];
    return cells_;
  }

 private:
  std::vector<Cell> cells_;
  std::vector<std::string> unquoted_;  // reused from line to line
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

double parse_number(const Cell& cell, const std::string& file, int line_no) {
  std::string_view s = trim(cell.text);
  if (s.empty()) throw InputError({file, line_no, cell.col}, "empty cell, expected a number");
  std::string_view digits = s;
  if (digits.front() == '+') digits.remove_prefix(1);  // from_chars does not take a leading '+'
  double v = 0;
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (res.ec == std::errc::result_out_of_range)
    throw InputError({file, line_no, cell.col}, "'" + std::string(s) + "' is out of the range of a double");
  if (res.ec != std::errc() || res.ptr != digits.data() + digits.size())
    throw InputError({file, line_no, cell.col}, "'" + std::string(s) + "' is not a number");
  return v;
}

}  // namespace

std::optional<std::size_t> Table::find(std::string_view name) const {
  for (size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return c;
  for (size_t c = 0; c < names.size(); ++c)
    if (split_unit(names[c]).name == name) return c;
  return std::nullopt;
}

CsvOptions csv_options(FirstColumn first) {
  CsvOptions o;
  if (first == FirstColumn::Any) o.time_column.clear(), o.time_first = false;
  return o;
}

namespace {

const char* const kScopeHeader = "scope files start with the header `t,<label>,...`";

// A first line of numbers is data without a header, not a header of odd names.
bool all_numbers(const std::vector<Cell>& cells) {
  for (const Cell& cell : cells) {
    const std::string_view s = trim(cell.text);
    double v = 0;
    const char* begin = s.data() + (!s.empty() && s.front() == '+' ? 1 : 0);
    const auto res = std::from_chars(begin, s.data() + s.size(), v);
    if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size()) return false;
  }
  return true;
}

// Finds the time column of a parsed header, or says why there is none where the header is.
std::size_t time_column_of(const Table& table, const std::vector<Cell>& cells, const CsvOptions& options) {
  const SourceLoc header{table.file, table.header_line, 1};
  if (all_numbers(cells)) {
    throw InputError(
        header, "the first line holds numbers, expected a header line naming the columns",
        {"write a first line such as `" + options.time_column + ",<name>,...` (" + kScopeHeader + ")"});
  }
  if (options.time_first) {
    if (split_unit(table.names[0]).name != options.time_column && table.names[0] != options.time_column)
      throw InputError(header,
                       "the first column is '" + table.names[0] + "', expected '" + options.time_column + "'",
                       {kScopeHeader});
    return 0;
  }
  if (const auto c = table.find(options.time_column)) return *c;
  InputError err(header, "no time column '" + options.time_column + "' in the header");
  std::vector<std::string> bare;
  for (const auto& n : table.names) bare.push_back(split_unit(n).name);
  const std::string guess = closest_match(options.time_column, bare);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  std::string all;
  for (const auto& n : table.names) all += (all.empty() ? "" : ", ") + n;
  err.add_note("the columns are: " + all);
  throw err;
}

}  // namespace

namespace {

// Asks for transparent huge pages under a large buffer about to be written: each first touch of a 4 KiB page
// is a fault, and reading a 500 MB file and its table into 4 KiB pages spent more time in those faults than
// in parsing (10^7 rows: 3.4 s of CPU, 1.9 s with huge pages, on a 2-core VM).
void huge_pages(void* p, size_t n) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + n) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // a hint only
}

}  // namespace

Table parse_csv_table(std::string_view text, const std::string& file, const CsvOptions& options) {
  Table table;
  table.file = file;
  // Filled column by column in place: `capacity` rows per column, the number of lines after the header (at
  // least the rows), so a table of 10^7 rows is neither regrown nor transposed.
  size_t capacity = 0;
  bool have_header = false;
  const bool timed = !options.time_column.empty();
  int line_no = 0;
  double last_t = 0;
  size_t pos = 0;
  LineSplitter splitter;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;
    const std::vector<Cell>& cells = splitter.split(line, file, line_no);

    if (!have_header) {
      have_header = true;
      table.header_line = line_no;
      for (const Cell& cell : cells) {
        const std::string name(trim(cell.text));
        if (name.empty()) throw InputError({file, line_no, cell.col}, "empty column name in the header");
        for (size_t c = 0; c < table.names.size(); ++c) {
          if (table.names[c] == name)
            throw InputError({file, line_no, cell.col},
                             "duplicate column '" + name + "' (also column " + std::to_string(c + 1) + ")");
        }
        table.names.push_back(name);
        table.header_cols.push_back(cell.col);
      }
      if (timed) table.time_index = time_column_of(table, cells, options);
      const std::string_view rest = text.substr(std::min(pos, text.size()));
      capacity = static_cast<size_t>(std::count(rest.begin(), rest.end(), '\n')) + 1;
      table.data.reserve(capacity * table.names.size());
      huge_pages(table.data.data(), capacity * table.names.size() * sizeof(double));
      table.data.resize(capacity * table.names.size());
      continue;
    }

    const size_t n = table.names.size();
    if (cells.size() != n) {
      const int col = cells.size() > n ? cells[n].col : static_cast<int>(line.size()) + 1;
      throw InputError({file, line_no, col}, "row has " + std::to_string(cells.size()) +
                                                 " cells, the header has " + std::to_string(n) + " columns");
    }
    for (size_t c = 0; c < n; ++c) {
      const double v = parse_number(cells[c], file, line_no);
      if (timed && c == table.time_index) {
        if (!std::isfinite(v)) throw InputError({file, line_no, cells[c].col}, "time is not a finite number");
        if (table.rows > 0 && v < last_t)
          throw InputError({file, line_no, cells[c].col}, "time goes backwards: t=" + format_number(v) +
                                                              " after t=" + format_number(last_t) +
                                                              " (sort the rows by time)");
        last_t = v;
      } else if (options.finite && !std::isfinite(v)) {
        throw InputError({file, line_no, cells[c].col},
                         "'" + std::string(trim(cells[c].text)) +
                             "' is not a finite number: every cell needs a value (fill the gap, or split "
                             "the file at it)");
      }
      table.data[c * capacity + table.rows] = v;
    }
    ++table.rows;
  }
  if (!have_header) throw InputError({file, 1, 1}, "empty file, expected a header line", {kScopeHeader});

  // Each column down to its place for `rows` rows per column (blank lines left room unused).
  for (size_t c = 1; c < table.names.size(); ++c)
    std::copy_n(table.data.begin() + static_cast<std::ptrdiff_t>(c * capacity), table.rows,
                table.data.begin() + static_cast<std::ptrdiff_t>(c * table.rows));
  table.data.resize(table.rows * table.names.size());
  return table;
}

Table read_csv_table(const std::string& path, const CsvOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError({path, 0, 0}, "is a directory, expected a CSV file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open file");
  // The table is read whole into memory: a file past this (or a device that never ends, /dev/zero) is
  // refused rather than read until memory runs out.
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{4} << 30;
  const auto too_large = [&] {
    return InputError({path, 0, 0}, "is larger than 4 GiB, more than blocksim reads into memory as a table");
  };
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxBytes) throw too_large();
  // The bytes go into a buffer that is not zeroed first (a string's resize would write as many zeros as the
  // file has bytes before the read overwrote them): the file's size, grown for a file that grows while read,
  // a pipe or a device.
  size_t capacity = !ec && size > 0 ? static_cast<size_t>(size) : size_t{1} << 16;
  auto bytes = std::make_unique_for_overwrite<char[]>(capacity);
  huge_pages(bytes.get(), capacity);
  size_t length = 0;
  while (true) {
    if (length == capacity) {
      if (in.peek() == std::char_traits<char>::eof()) break;
      if (capacity > kMaxBytes) throw too_large();
      auto bigger = std::make_unique_for_overwrite<char[]>(2 * capacity);
      huge_pages(bigger.get(), 2 * capacity);
      std::copy_n(bytes.get(), length, bigger.get());
      bytes = std::move(bigger);
      capacity *= 2;
    }
    in.read(bytes.get() + length, static_cast<std::streamsize>(capacity - length));
    length += static_cast<size_t>(in.gcount());
    if (length > kMaxBytes) throw too_large();
    if (!in) break;
  }
  return parse_csv_table({bytes.get(), length}, path, options);
}

std::vector<std::vector<std::string>> read_csv_cells(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open file");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  int line_no = 0;
  LineSplitter splitter;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const std::vector<Cell>& cells = splitter.split(line, path, line_no);
    if (!rows.empty() && cells.size() != rows.front().size()) {
      const size_t n = rows.front().size();
      const int col = cells.size() > n ? cells[n].col : static_cast<int>(line.size()) + 1;
      throw InputError({path, line_no, col}, "row has " + std::to_string(cells.size()) + " cells, the header has " +
                                                 std::to_string(n) + " columns");
    }
    std::vector<std::string> row;
    for (const Cell& c : cells) row.emplace_back(trim(c.text));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::string> read_csv_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open file");
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    std::vector<std::string> out;
    LineSplitter splitter;
    for (const Cell& c : splitter.split(line, path, line_no)) out.emplace_back(trim(c.text));
    return out;
  }
  return {};
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string q = "\"";
  for (const char c : text) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace blocksim
