// The study's readers of its own CSV files: the reference table (read_reference_csv, study_run.hpp) and a
// sweep's sweep.csv (read_sweep_csv, phases.hpp).
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <utility>

#include "tuning/study/phases.hpp"
#include "util/input_error.hpp"

namespace blocksim::tuning {

namespace {

// CSV cells of one line; "..." quoting with "" for a quote. Returns the cells and their 1-based columns.
std::vector<std::pair<std::string, int>> split_csv_line(const std::string& line) {
  std::vector<std::pair<std::string, int>> cells;
  std::size_t i = 0;
  while (true) {
    const int col = static_cast<int>(i) + 1;
    std::string cell;
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (i < line.size()) {
        if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          cell += '"', i += 2;
        } else if (line[i] == '"') {
          ++i;
          break;
        } else {
          cell += line[i++];
        }
      }
      while (i < line.size() && line[i] != ',') ++i;
    } else {
      while (i < line.size() && line[i] != ',') cell += line[i++];
    }
    cells.emplace_back(cell, col);
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return cells;
}

// The records of a CSV file with the line each starts on: a quoted cell may hold line breaks (csv_cell quotes
// a sweep's error messages, which can have notes on further lines), so records are split at line breaks
// outside quotes only. A "\r" before a break is dropped.
std::vector<std::pair<std::string, int>> read_records(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError({path, 0, 0}, "cannot open '" + path + "'");
  std::vector<std::pair<std::string, int>> records;
  std::string record;
  bool quoted = false;
  int line = 1, start = 1;
  for (char c; f.get(c);) {
    if (c == '"') quoted = !quoted;
    if (c == '\n') {
      ++line;
      if (!quoted) {
        if (!record.empty() && record.back() == '\r') record.pop_back();
        records.emplace_back(std::move(record), start);
        record.clear();
        start = line;
        continue;
      }
    }
    record += c;
  }
  if (!record.empty()) records.emplace_back(std::move(record), start);
  return records;
}

bool parse_double(const std::string& text, double& v) {
  if (text == "nan" || text == "NaN") {
    v = std::nan("");
    return true;
  }
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

}  // namespace

SweepTable read_sweep_csv(const std::string& path, const Spec& spec) {
  SweepTable t;
  for (const auto& a : spec.sweep.axes) t.axes.push_back(a.name);
  for (const auto& term : spec.terms) t.terms.push_back(term.name);
  const auto records = read_records(path);
  if (records.empty())
    throw InputError({path, 1, 1}, "sweep.csv is empty: no header line",
                     {"it is written by `blocksim sweep`; run the sweep again"});
  std::map<std::string, std::size_t> col;
  const auto header = split_csv_line(records[0].first);
  for (std::size_t k = 0; k < header.size(); ++k) col[header[k].first] = k;
  // Every axis and term of the spec, and the status, has its column (run_sweep writes them all).
  std::vector<std::string> needed = t.axes;
  needed.insert(needed.end(), t.terms.begin(), t.terms.end());
  needed.push_back("status");
  for (const auto& name : needed)
    if (!col.count(name))
      throw InputError(
          {path, records[0].second, 1}, "the header has no column '" + name + "'",
          {"a sweep.csv of this spec has the columns run, its axes, its terms, total, status, error"});
  for (std::size_t r = 1; r < records.size(); ++r) {
    const std::string& text = records[r].first;
    const int line = records[r].second;
    if (text.empty()) continue;
    const auto cells = split_csv_line(text);
    // A number cell: empty (or missing) is NaN; anything else must be a number.
    const auto number = [&](const std::string& name) {
      const std::size_t k = col.at(name);
      double v = std::nan("");
      if (k < cells.size() && !cells[k].first.empty() && !parse_double(cells[k].first, v))
        throw InputError({path, line, cells[k].second},
                         "'" + cells[k].first + "' is not a number (column '" + name + "')");
      return v;
    };
    SweepRow row;
    for (const auto& a : t.axes) row.axes.push_back(number(a));
    for (const auto& name : t.terms) row.terms[name] = number(name);
    const std::size_t s = col.at("status");
    row.status = s < cells.size() ? cells[s].first : std::string();
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::map<std::pair<std::string, int>, std::map<std::string, double>> read_reference_csv(
    const std::string& path) {
  std::map<std::pair<std::string, int>, std::map<std::string, double>> out;
  const auto records = read_records(path);
  if (records.empty()) throw InputError({path, 1, 1}, "the reference table is empty");
  const auto header = split_csv_line(records[0].first);
  if (header.size() < 2 || header[0].first != "controller" || header[1].first != "link")
    throw InputError({path, 1, 1}, "a reference table starts with the columns controller,link");
  for (std::size_t r = 1; r < records.size(); ++r) {
    const auto& [text, line] = records[r];
    if (text.empty()) continue;
    const auto cells = split_csv_line(text);
    if (cells.size() != header.size())
      throw InputError({path, line, 1}, "row has " + std::to_string(cells.size()) + " cells, the header " +
                                            std::to_string(header.size()));
    double link = 0;
    // At most 6, as a study's links: also keeps the cast to int defined (1e300 and inf are whole numbers).
    if (!parse_double(cells[1].first, link) || link != std::floor(link) || link < 1 || link > 6)
      throw InputError({path, line, cells[1].second}, "link must be a whole number from 1 to 6");
    auto& row = out[{cells[0].first, static_cast<int>(link)}];
    for (std::size_t c = 2; c < cells.size(); ++c) {
      double v = 0;
      if (cells[c].first.empty()) continue;
      if (!parse_double(cells[c].first, v))
        throw InputError({path, line, cells[c].second}, "'" + cells[c].first + "' is not a number");
      row[header[c].first] = v;
    }
  }
  return out;
}

}  // namespace blocksim::tuning
