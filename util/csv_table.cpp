#include "util/csv_table.hpp"

#include <charconv>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "util/column_name.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

struct Cell {
  std::string text;
  int col;  // 1-based column of the cell's first character
};

// Splits one line (without its newline) into cells. Quotes follow RFC 4180 within a line.
std::vector<Cell> split_line(std::string_view line, const std::string& file, int line_no) {
  std::vector<Cell> cells;
  size_t i = 0;
  while (true) {
    Cell cell{"", static_cast<int>(i) + 1};
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cell.text += '"';
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        cell.text += line[i++];
      }
      if (!closed) throw InputError({file, line_no, cell.col}, "unterminated quoted cell");
      if (i < line.size() && line[i] != ',')
        throw InputError({file, line_no, static_cast<int>(i) + 1}, "unexpected text after a quoted cell");
    } else {
      const size_t end = std::min(line.find(',', i), line.size());
      cell.text.assign(line.substr(i, end - i));
      i = end;
    }
    cells.push_back(std::move(cell));
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return cells;
}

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

Table parse_csv_table(std::string_view text, const std::string& file, const CsvOptions& options) {
  Table table;
  table.file = file;
  std::vector<double> row_major;
  bool have_header = false;
  const bool timed = !options.time_column.empty();
  int line_no = 0;
  double last_t = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;
    std::vector<Cell> cells = split_line(line, file, line_no);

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
      row_major.push_back(v);
    }
    ++table.rows;
  }
  if (!have_header) throw InputError({file, 1, 1}, "empty file, expected a header line", {kScopeHeader});

  const size_t n = table.names.size();
  table.data.resize(row_major.size());
  for (size_t r = 0; r < table.rows; ++r)
    for (size_t c = 0; c < n; ++c) table.data[c * table.rows + r] = row_major[r * n + c];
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
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxBytes) throw too_large();
  }
  return parse_csv_table(text, path, options);
}

std::vector<std::vector<std::string>> read_csv_cells(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open file");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    std::vector<Cell> cells = split_line(line, path, line_no);
    if (!rows.empty() && cells.size() != rows.front().size()) {
      const size_t n = rows.front().size();
      const int col = cells.size() > n ? cells[n].col : static_cast<int>(line.size()) + 1;
      throw InputError({path, line_no, col}, "row has " + std::to_string(cells.size()) + " cells, the header has " +
                                                 std::to_string(n) + " columns");
    }
    std::vector<std::string> row;
    for (auto& c : cells) row.emplace_back(trim(c.text));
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
    for (auto& c : split_line(line, path, line_no)) out.emplace_back(trim(c.text));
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
