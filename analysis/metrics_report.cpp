#include "analysis/metrics_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "util/column_name.hpp"
#include "util/csv_table.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::analysis {

namespace {

const char* const kStepFields[] = {
    "overshoot_pct", "rise_time_s", "settling_time_s", "steady_state_error", "final_error", "mse", "iae",
    "ise",           "itae"};
const char* const kTorqueFields[] = {"peak_abs", "total_variation_per_s", "hf_power_share"};

SourceLoc header_loc(const Table& table) {
  return {table.file, 1, 1};
}

std::vector<std::string> data_names(const Table& table) {
  return {table.names.begin() + 1, table.names.end()};
}

size_t require_column(const Table& table, const std::string& name, const std::string& what) {
  const auto c = table.find(name);
  if (c && *c != 0) return *c;
  InputError err(header_loc(table), "no " + what + " column '" + name + "' in the header");
  std::vector<std::string> bare;
  for (const auto& n : data_names(table)) bare.push_back(split_unit(n).name);
  const std::string guess = closest_match(name, bare);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  std::string all;
  for (const auto& n : data_names(table)) all += (all.empty() ? "" : ", ") + n;
  err.add_note("its columns are: t" + (all.empty() ? std::string() : ", " + all));
  throw err;
}

std::optional<double> parse_double(const std::string& s) {
  double v = 0;
  const char* b = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const auto res = std::from_chars(b, s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

bool is_ref_name(const std::string& header) {
  const std::string name = split_unit(header).name;
  return name.size() > 4 && name.compare(name.size() - 4, 4, "_ref") == 0;
}

void append_row(std::string& out, const std::vector<std::string>& cells, bool markdown) {
  if (markdown) out += "| ";
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += markdown ? " | " : ",";
    out += cells[i];
  }
  out += markdown ? " |\n" : "\n";
}

std::string md_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v == 0 ? 0.0 : v);
  return buf;
}

std::string format(const Report& report, bool markdown) {
  const bool any_torque = std::any_of(report.rows.begin(), report.rows.end(),
                                      [](const ReportRow& r) { return r.torque.has_value(); });
  const bool files =
      std::any_of(report.rows.begin(), report.rows.end(), [](const ReportRow& r) { return !r.file.empty(); });
  std::vector<std::string> header;
  if (files) header.emplace_back("file");
  header.emplace_back("column");
  for (const char* f : kStepFields) header.emplace_back(f);
  if (any_torque)
    for (const char* f : kTorqueFields) header.emplace_back(f);
  std::string out;
  append_row(out, header, markdown);
  if (markdown) {
    std::vector<std::string> rule(files ? 2 : 1, "---");
    for (size_t i = rule.size(); i < header.size(); ++i) rule.emplace_back("---:");
    append_row(out, rule, true);
  }
  auto num = [&](double v) { return markdown ? md_number(v) : format_number(v); };
  for (const ReportRow& row : report.rows) {
    std::vector<std::string> cells;
    if (files) cells.push_back(markdown ? row.file : csv_cell(row.file));
    cells.push_back(markdown ? row.column : csv_cell(row.column));
    if (row.step) {
      const StepMetrics& m = *row.step;
      for (double v : {m.overshoot_pct, m.rise_time, m.settling_time, m.steady_state_error, m.final_error,
                       m.mse, m.iae, m.ise, m.itae})
        cells.push_back(num(v));
    } else {
      cells.resize(cells.size() + std::size(kStepFields));
    }
    if (any_torque) {
      if (row.torque) {
        for (double v : {row.torque->peak_abs, row.torque->total_variation_per_s, row.torque->hf_power_share})
          cells.push_back(num(v));
      } else {
        cells.resize(cells.size() + std::size(kTorqueFields));
      }
    }
    append_row(out, cells, markdown);
  }
  return out;
}

}  // namespace

Report build_report(const Table& table, const ReportOptions& options) {
  if (table.rows < 2)
    throw InputError({table.file, 1, 1}, "needs at least 2 data rows, found " + std::to_string(table.rows));

  // The one reference given on the command line, if any.
  std::optional<size_t> ref_col;
  std::optional<double> ref_value;
  if (options.ref) {
    const auto c = table.find(*options.ref);
    if (c && *c != 0) {
      ref_col = c;
    } else if (auto v = parse_double(*options.ref)) {
      ref_value = v;
    } else {
      InputError err(header_loc(table), "--ref '" + *options.ref + "' is neither a number nor a column");
      std::vector<std::string> bare;
      for (const auto& n : data_names(table)) bare.push_back(split_unit(n).name);
      const std::string guess = closest_match(*options.ref, bare);
      if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
      throw err;
    }
  }

  std::vector<size_t> torque_cols;
  for (const auto& name : options.torque) {
    const size_t c = require_column(table, name, "torque");
    if (std::find(torque_cols.begin(), torque_cols.end(), c) == torque_cols.end()) torque_cols.push_back(c);
  }

  // (data column, reference column or nullopt for the constant)
  std::vector<std::pair<size_t, std::optional<size_t>>> step_cols;
  Report report;
  auto partner = [&](size_t c) { return table.find(reference_name_for(table.names[c])); };
  if (!options.columns.empty()) {
    for (const auto& name : options.columns) {
      const size_t c = require_column(table, name, "data");
      std::optional<size_t> r = ref_col;
      if (!options.ref) {
        r = partner(c);
        if (!r)
          throw InputError(
              header_loc(table), "no reference for column '" + table.names[c] + "'",
              {"pass --ref VALUE|COLUMN, or add a column '" + reference_name_for(table.names[c]) + "'"});
      }
      step_cols.emplace_back(c, r);
    }
  } else {
    for (size_t c = 1; c < table.columns(); ++c) {
      if (c == ref_col || is_ref_name(table.names[c])) continue;
      if (std::find(torque_cols.begin(), torque_cols.end(), c) != torque_cols.end()) continue;
      if (options.ref) {
        step_cols.emplace_back(c, ref_col);
      } else if (auto r = partner(c)) {
        step_cols.emplace_back(c, r);
      } else {
        report.skipped.push_back(table.names[c]);
      }
    }
  }
  if (step_cols.empty() && torque_cols.empty()) {
    InputError err(header_loc(table), "nothing to measure: no data column has a reference");
    err.add_note(
        "pass --ref VALUE|COLUMN, name reference columns '<column>_ref', or list torque columns with "
        "--torque");
    throw err;
  }

  const auto t = table.time();
  TorqueWorkspace work;
  auto torque_of = [&](size_t c) { return torque_metrics(t, table.column(c), options.torque_options, work); };
  for (const auto& [c, r] : step_cols) {
    ReportRow row;
    row.column = table.names[c];
    if (r) {
      row.reference = table.names[*r];
      row.step = step_metrics(t, table.column(c), table.column(*r), options.step);
    } else {
      row.reference = format_number(*ref_value);
      row.step = step_metrics(t, table.column(c), *ref_value, options.step);
    }
    if (std::find(torque_cols.begin(), torque_cols.end(), c) != torque_cols.end()) row.torque = torque_of(c);
    report.rows.push_back(std::move(row));
  }
  for (size_t c : torque_cols) {
    const bool done =
        std::any_of(step_cols.begin(), step_cols.end(), [&](const auto& sc) { return sc.first == c; });
    if (done) continue;
    ReportRow row;
    row.column = table.names[c];
    row.torque = torque_of(c);
    report.rows.push_back(std::move(row));
  }
  return report;
}

std::string format_report_csv(const Report& report) {
  return format(report, false);
}
std::string format_report_markdown(const Report& report) {
  return format(report, true);
}

}  // namespace blocksim::analysis
