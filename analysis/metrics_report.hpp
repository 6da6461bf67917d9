#pragma once
// What `blocksim metrics` computes from one scope table: which columns are measured against which reference,
// and the CSV / Markdown table it prints. Kept out of apps/ so it can be tested without running the program.
//
// Column selection:
// - Step rows: the --columns given, else every column except t, the --ref column, columns named `*_ref` and
// the
//   --torque columns. Without --ref, each data column `x` (or `x[unit]`) is measured against its partner
//   column `x_ref` (any unit); with --ref, every data column against that one reference. When --columns is
//   not given and there is no --ref, columns without a partner are skipped (and listed in `skipped`); a named
//   column without a reference is an error.
// - Torque rows: the --torque columns (no reference needed). A column in both lists gets one row with both
// parts.
#include <optional>
#include <string>
#include <vector>

#include "util/csv_table.hpp"
#include "analysis/step_metrics.hpp"
#include "analysis/torque_metrics.hpp"

namespace blocksim::analysis {

// Every member has a default (the `{}`s say so to GCC), so a designated initializer names only what it sets.
struct ReportOptions {
  std::optional<std::string> ref{};    // a number, or a column name
  std::vector<std::string> columns{};  // empty: the default selection
  std::vector<std::string> torque{};
  StepOptions step{};
  TorqueOptions torque_options{};
};

struct ReportRow {
  std::string file;       // the scope file, when a report covers several ("" otherwise: no file column)
  std::string column;     // the header as written
  std::string reference;  // the reference column's header, or the constant as text; "" for torque-only rows
  std::optional<StepMetrics> step;
  std::optional<TorqueMetrics> torque;
};

struct Report {
  std::vector<ReportRow> rows;
  std::vector<std::string> skipped;  // default-selected columns left out for want of a reference
};

// Throws InputError (at the table's file) for unknown columns, a missing reference, fewer than 2 rows, or
// nothing to measure.
Report build_report(const Table& table, const ReportOptions& options);

// One header line and one line per row; numbers in shortest round-trip form, "nan" where a figure is
// undefined (never rose, never settled), an empty cell where it does not apply (step figures of a torque-only
// row).
std::string format_report_csv(const Report& report);
// The same table in Markdown, numbers to 6 significant digits for reading.
std::string format_report_markdown(const Report& report);

}  // namespace blocksim::analysis
