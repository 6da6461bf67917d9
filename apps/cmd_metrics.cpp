// `blocksim metrics CSV... [--ref VALUE|COLUMN] [--columns a,b] [--band F] [--torque a,b] [--cutoff HZ]
//  [--format csv|md]`: step-response, error and torque figures of scope files, one row per column (with a
//  first column `file` when there are several).
// The definitions live in analysis/step_metrics.hpp and torque_metrics.hpp.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "logio/log_reader.hpp"
#include "util/csv_table.hpp"
#include "analysis/metrics_report.hpp"
#include "apps/commands.hpp"
#include "util/input_error.hpp"

namespace blocksim::apps {

namespace {
struct MetricsArgs {
  std::vector<std::string> csv;
  std::string ref;
  std::vector<std::string> columns, torque;
  double band = 0.02;
  double cutoff = 5.0;
  std::string format = "csv";
};

int run_metrics(const MetricsArgs& a, bool ref_given) {
  try {
    analysis::ReportOptions o;
    if (ref_given) o.ref = a.ref;
    o.columns = a.columns;
    o.torque = a.torque;
    o.step.band = a.band;
    o.torque_options.cutoff_hz = a.cutoff;
    analysis::Report all;
    for (const std::string& csv : a.csv) {
      analysis::Report report = analysis::build_report(read_log_table(csv), o);
      if (!report.skipped.empty()) {
        std::string names;
        for (const auto& s : report.skipped) names += (names.empty() ? "" : ", ") + s;
        std::cerr << csv << ": note: skipped columns without a reference: " << names
                  << " (pass --ref, or name a reference column '<column>_ref')\n";
      }
      for (auto& row : report.rows) {
        if (a.csv.size() > 1) row.file = csv;
        all.rows.push_back(std::move(row));
      }
    }
    std::cout << (a.format == "md" ? analysis::format_report_markdown(all) : analysis::format_report_csv(all));
    return 0;
  } catch (const InputError& e) {
    std::cerr << e.formatted() << "\n";
    return 2;
  }
}
}  // namespace

void add_metrics_command(CLI::App& app, int& status) {
  auto args = std::make_shared<MetricsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "metrics", "Step-response, tracking-error and torque metrics of scope CSV files, one row per column");
  cmd->add_option(
         "csv", args->csv,
         "Scope CSV files (header t,<label>,...); with several, the table's first column names the file")
      ->required();
  CLI::Option* ref = cmd->add_option(
      "--ref", args->ref,
      "Reference: a number or a column name. Default: each column x against its column x_ref");
  cmd->add_option("--columns", args->columns,
                  "Columns to measure against the reference (default: all others)")
      ->delimiter(',');
  cmd->add_option("--torque", args->torque, "Torque columns: peak |tau| and chattering index")
      ->delimiter(',');
  cmd->add_option("--band", args->band, "Settling band as a fraction of the step")
      ->default_val(0.02)
      ->check(CLI::Validator(
          [](std::string& s) {
            char* end = nullptr;
            const double v = std::strtod(s.c_str(), &end);
            const bool ok = end != s.c_str() && *end == '\0' && v > 0 && v < 1;
            return ok ? std::string() : "must be a number in (0, 1), got " + s;
          },
          "in (0, 1)"));
  cmd->add_option("--cutoff", args->cutoff, "Cut-off frequency [Hz] of the high-frequency power share")
      ->default_val(5.0)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--format", args->format, "Output table format")
      ->default_val("csv")
      ->check(CLI::IsMember({"csv", "md"}));
  cmd->callback([args, ref, &status] { status = run_metrics(*args, ref->count() > 0); });
}

}  // namespace blocksim::apps
