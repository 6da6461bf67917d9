// Column selection, references and table formatting of `blocksim metrics`, on small hand-made tables.
#include "analysis/metrics_report.hpp"

#include <gtest/gtest.h>

#include "tests/support/error_text.hpp"
#include "util/input_error.hpp"

namespace blocksim::analysis {
namespace {

// y = {0, 1, 2, 3} at t = {0, 1, 2, 3} against r = 1: e = {1, 0, −1, −2}, MSE 1.5 (see step_metrics_test).
const char* const kCsv =
    "t,q1[rad],q1_ref[rad],q2,tau1[Nm]\n"
    "0,0,1,5,1\n"
    "1,1,1,5,-1\n"
    "2,2,1,5,1\n"
    "3,3,1,5,-1\n";

std::string error_of(const Table& t, const ReportOptions& o) {
  return testing::error_text([&] { build_report(t, o); });
}

TEST(MetricsReport, PairsColumnsWithTheirRefColumnsByDefault) {
  const Table t = parse_csv_table(kCsv, "f.csv");
  const Report r = build_report(t, {});
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0].column, "q1[rad]");
  EXPECT_EQ(r.rows[0].reference, "q1_ref[rad]");
  EXPECT_DOUBLE_EQ(r.rows[0].step->mse, 1.5);
  // q2 has no q2_ref; tau1 was not named a torque column.
  EXPECT_EQ(r.skipped, (std::vector<std::string>{"q2", "tau1[Nm]"}));
}

TEST(MetricsReport, ConstantReferenceAppliesToAllDataColumns) {
  const Table t = parse_csv_table(kCsv, "f.csv");
  const Report r = build_report(t, {.ref = "1", .torque = {"tau1"}});
  ASSERT_EQ(r.rows.size(), 3u);  // q1, q2 (q1_ref is a reference by its name), then tau1
  EXPECT_EQ(r.rows[1].column, "q2");
  EXPECT_DOUBLE_EQ(r.rows[1].step->mse, 16);  // e = −4 throughout
  EXPECT_EQ(r.rows[2].column, "tau1[Nm]");
  EXPECT_FALSE(r.rows[2].step.has_value());
  EXPECT_DOUBLE_EQ(r.rows[2].torque->total_variation_per_s, 6.0 / 3.0);
}

TEST(MetricsReport, ColumnReferenceAndExplicitColumns) {
  const Table t = parse_csv_table(kCsv, "f.csv");
  const Report r = build_report(t, {.ref = "q2", .columns = {"q1"}});
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0].reference, "q2");
  EXPECT_DOUBLE_EQ(r.rows[0].step->final_reference, 5);
  EXPECT_DOUBLE_EQ(r.rows[0].step->mse, (25 + 16 + 9 + 4) / 4.0);
}

TEST(MetricsReport, Errors) {
  const Table t = parse_csv_table(kCsv, "f.csv");
  EXPECT_EQ(error_of(t, {.columns = {"q3"}}).substr(0, 56),
            "f.csv:1:1: error: no data column 'q3' in the header\nf.cs");
  EXPECT_NE(error_of(t, {.columns = {"q3"}}).find("note: did you mean 'q1'?"), std::string::npos);
  EXPECT_EQ(error_of(t, {.columns = {"q2"}}).substr(0, 46), "f.csv:1:1: error: no reference for column 'q2'");
  EXPECT_EQ(error_of(t, {.ref = "abc"}).substr(0, 60),
            "f.csv:1:1: error: --ref 'abc' is neither a number nor a colu");
  EXPECT_EQ(error_of(t, {.torque = {"tau9"}}).substr(0, 55),
            "f.csv:1:1: error: no torque column 'tau9' in the header");
  const Table one = parse_csv_table("t,a\n0,1\n", "g.csv");
  EXPECT_EQ(error_of(one, {}), "g.csv:1:1: error: needs at least 2 data rows, found 1");
  const Table none = parse_csv_table("t,a\n0,1\n1,2\n", "h.csv");
  EXPECT_EQ(error_of(none, {}).substr(0, 70),
            "h.csv:1:1: error: nothing to measure: no data column has a reference\nh");
}

TEST(MetricsReport, CsvFormat) {
  const Table t = parse_csv_table(kCsv, "f.csv");
  const std::string csv = format_report_csv(build_report(t, {.torque = {"tau1"}}));
  EXPECT_EQ(
      csv,
      "column,overshoot_pct,rise_time_s,settling_time_s,steady_state_error,final_error,mse,iae,ise,itae,"
      "peak_abs,total_variation_per_s,hf_power_share\n"
      "q1[rad],200,0.8,nan,2,2,1.5,2.5,3.5,5,,,\n"
      "tau1[Nm],,,,,,,,,,1,2,0\n");
}

TEST(MetricsReport, CsvFormatWithoutTorqueHasNoTorqueColumns) {
  const Table t = parse_csv_table(kCsv, "f.csv");
  const std::string csv = format_report_csv(build_report(t, {}));
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "column,overshoot_pct,rise_time_s,settling_time_s,steady_state_error,final_error,mse,iae,ise,itae");
}

TEST(MetricsReport, MarkdownFormat) {
  const Table t = parse_csv_table("t,y,y_ref\n0,0,3\n3,1,3\n", "f.csv");
  const std::string md = format_report_markdown(build_report(t, {}));
  // e = {3, 2}: mse 6.5, iae 7.5, ise 19.5, itae 0.5·(0 + 3·2)·3 = 9, overshoot 0, never rises past 90 %.
  EXPECT_EQ(md,
            "| column | overshoot_pct | rise_time_s | settling_time_s | steady_state_error | final_error | "
            "mse | iae | "
            "ise | itae |\n"
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n"
            "| y | 0 | nan | nan | 2 | 2 | 6.5 | 7.5 | 19.5 | 9 |\n");
}

}  // namespace
}  // namespace blocksim::analysis
