// bin/bench_report (bench/report/): the benchmark figures' table from hand-written Google Benchmark JSON and
// targets, its statistics and ratios, the "not run" rows, the malformed-input errors, and the README's
// performance table being its output over the recorded inputs.
#include "bench/report/report.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/error_text.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

using bench::Best;
using bench::best_of;
using bench::render_report;
using bench::report_main;
using testing::error_text;
using testing::TempDir;

// Two repetitions of each benchmark (cpu_time 50 and 40 for generated, 100 and 120 for generic) and the
// aggregates Google Benchmark adds with --benchmark_repetitions, whose values must not count.
const char* kDynamics = R"({
  "context": {"host_name": "test", "num_cpus": 2},
  "benchmarks": [
    {"name": "BM_f/generated:1", "run_type": "iteration", "repetitions": 2, "repetition_index": 0,
     "cpu_time": 50, "rate": 10, "time_unit": "ns"},
    {"name": "BM_f/generated:1", "run_type": "iteration", "repetitions": 2, "repetition_index": 1,
     "cpu_time": 40, "rate": 30, "time_unit": "ns"},
    {"name": "BM_f/generated:0", "run_type": "iteration", "repetitions": 2, "repetition_index": 0,
     "cpu_time": 100, "time_unit": "ns"},
    {"name": "BM_f/generated:0", "run_type": "iteration", "repetitions": 2, "repetition_index": 1,
     "cpu_time": 120, "time_unit": "ns"},
    {"name": "BM_f/generated:1_mean", "run_name": "BM_f/generated:1", "run_type": "aggregate",
     "aggregate_name": "mean", "cpu_time": 1, "time_unit": "ns"},
    {"name": "BM_f/generated:1", "run_type": "aggregate", "aggregate_name": "min", "cpu_time": 1, "rate": 1000}
  ]
}
)";

const char* kTargets = R"(sections:
  - name: dyn
    title: Dynamics (ns)
    value: generated
    baseline: generic
    defaults: {file: dyn.json, key: cpu_time, best: min}
    digits: 0
    figures:
      - {figure: "f, best", value: "BM_f/generated:1", baseline: "BM_f/generated:0", target: "ratio <= 0.35"}
      - {figure: "f, worst", value: {benchmark: "BM_f/generated:1", best: max},
         baseline: {benchmark: "BM_f/generated:0", best: max}, target: "ratio <= 0.35"}
      - {figure: "f, rate", value: {benchmark: "BM_f/generated:1", key: rate, best: max}, target: [">= 20", "< 31"],
         note: "hand"}
      - {figure: "f, absent", value: "BM_absent", baseline: "BM_f/generated:0", target: ">= 1"}
      - {figure: "f, no counter", value: {benchmark: "BM_f/generated:0", key: rate}, note: reference}
  - name: other
    value: evaluations/s
    defaults: {file: missing.json, key: items_per_second, best: max}
    digits: 1
    figures:
      - {figure: "no file", value: "x", target: ">= 1"}
)";

std::string rendered(const TempDir& dir, const std::vector<std::string>& sections = {}) {
  return render_report(dir.file("targets.yaml"), dir.path(), sections);
}

TEST(BenchReport, BestOfRepetitions) {
  EXPECT_EQ(best_of({3, 1, 2}, Best::Min), 1);
  EXPECT_EQ(best_of({3, 1, 2}, Best::Max), 3);
  EXPECT_EQ(best_of({3, 1, 2}, Best::Median), 2);
  EXPECT_EQ(best_of({4, 1, 3, 2}, Best::Median), 2);  // an even count: the lower middle one
  EXPECT_EQ(best_of({7}, Best::Median), 7);
}

TEST(BenchReport, RowsRatiosTargetsAndNotRun) {
  TempDir dir;
  dir.write("dyn.json", kDynamics);
  dir.write("targets.yaml", kTargets);
  // best: min of 50, 40 = 40 over min of 100, 120 = 100 (0.40, target missed); best: max 50 / 120 = 0.42;
  // the rate's max is 30 (the aggregate's 1000 is left out); BM_absent and missing.json are "not run".
  EXPECT_EQ(rendered(dir),
            "**Dynamics (ns)**\n"
            "\n"
            "| figure | generated | generic | ratio | target | met |\n"
            "|---|---:|---:|---:|---|---|\n"
            "| f, best | 40 | 100 | 0.40 | ratio <= 0.35 | no |\n"
            "| f, worst | 50 | 120 | 0.42 | ratio <= 0.35 | no |\n"
            "| f, rate | 30 | | | >= 20; < 31 (hand) | yes |\n"
            "| f, absent | not run | 100 | not run | >= 1 | not run |\n"
            "| f, no counter | not run | | | reference | |\n"
            "\n"
            "**other**\n"
            "\n"
            "| figure | evaluations/s | target | met |\n"
            "|---|---:|---|---|\n"
            "| no file | not run | >= 1 | not run |\n");
}

// Google Benchmark leaves --benchmark_out empty when --benchmark_filter matches nothing: not run, no error.
TEST(BenchReport, EmptyOutputIsNotRun) {
  TempDir dir;
  dir.write("dyn.json", "");
  dir.write("targets.yaml", kTargets);
  const std::string out = rendered(dir, {"dyn"});
  EXPECT_NE(out.find("| f, best | not run | not run | not run | ratio <= 0.35 | not run |\n"),
            std::string::npos)
      << out;
}

TEST(BenchReport, RatioTargetMetAndOneSection) {
  TempDir dir;
  dir.write("dyn.json", kDynamics);
  std::string targets = kTargets;
  targets.replace(targets.find("ratio <= 0.35"), 13, "ratio <= 0.40");  // 40 / 100 exactly: met
  dir.write("targets.yaml", targets);
  const std::string out = rendered(dir, {"dyn"});
  EXPECT_NE(out.find("| f, best | 40 | 100 | 0.40 | ratio <= 0.40 | yes |\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("other"), std::string::npos) << out;
}

TEST(BenchReport, MalformedJsonIsAnErrorAtItsPlace) {
  TempDir dir;
  dir.write("dyn.json",
            "{\"benchmarks\": [\n  {\"name\": \"BM_f\", \"cpu_time\": 1},\n  {\"name\": \"BM_g\",\n");
  dir.write("targets.yaml", kTargets);
  const std::string said = dir.relative(error_text([&] { rendered(dir); }));
  EXPECT_TRUE(said.starts_with("dyn.json:")) << said;
  EXPECT_NE(said.find(": error: "), std::string::npos) << said;

  // The program: the same message on stderr, exit status 2, nothing on stdout.
  std::ostringstream out, err;
  EXPECT_EQ(report_main({"--targets", dir.file("targets.yaml"), "--dir", dir.path()}, out, err), 2);
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(dir.relative(err.str()), said + "\n");
}

TEST(BenchReport, JsonWithoutBenchmarksOrWithBadNumbersIsAnError) {
  TempDir dir;
  dir.write("targets.yaml", kTargets);
  dir.write("dyn.json", "{\"context\": {}}\n");
  EXPECT_EQ(dir.relative(error_text([&] { rendered(dir); })),
            "dyn.json:1:1: error: not a Google Benchmark JSON file: no list \"benchmarks\"");
  dir.write("dyn.json",
            "{\"benchmarks\": [\n  {\"name\": \"BM_f/generated:1\", \"cpu_time\": \"fast\"}\n]}\n");
  EXPECT_EQ(dir.relative(error_text([&] { rendered(dir); })),
            "dyn.json:2:44: error: 'cpu_time' of benchmark 'BM_f/generated:1' must be a number");
}

TEST(BenchReport, BadTargetsAreErrorsAtTheirPlace) {
  TempDir dir;
  dir.write("dyn.json", kDynamics);
  std::string targets = kTargets;
  targets.replace(targets.find("ratio <= 0.35"), 13, "about 0.35");
  dir.write("targets.yaml", targets);
  EXPECT_EQ(
      dir.relative(error_text([&] { rendered(dir); })),
      "targets.yaml:9:94: error: a target is '[ratio] OP NUMBER' with OP <=, >=, < or >, got 'about 0.35'");
  targets = kTargets;
  targets.replace(targets.find("best: min"), 9, "best: least");
  dir.write("targets.yaml", targets);
  EXPECT_EQ(dir.relative(error_text([&] { rendered(dir); })),
            "targets.yaml:6:53: error: best must be min, max or median, got 'least'");
}

TEST(BenchReport, ProgramUsageAndUnknownSection) {
  TempDir dir;
  dir.write("dyn.json", kDynamics);
  dir.write("targets.yaml", kTargets);
  std::ostringstream out, err;
  EXPECT_EQ(report_main({"--bogus"}, out, err), 1);
  EXPECT_EQ(err.str(), "bench_report: unknown option --bogus (--help: usage)\n");
  std::ostringstream out2, err2;
  EXPECT_EQ(report_main({"--targets", dir.file("targets.yaml"), "--dir", dir.path(), "--section", "dym"},
                        out2, err2),
            2);
  EXPECT_EQ(
      dir.relative(err2.str()),
      "<command line>: error: no section 'dym' in targets.yaml\n<command line>: note: did you mean 'dyn'?\n");
}

// The stiff comparisons' printed tables (header, rows of blank-separated cells): rows picked by their
// columns, several rows pooled by the statistic, "-" and a missing column or row "not run".
TEST(BenchReport, TextTables) {
  TempDir dir;
  dir.write("scipy.txt",
            "problem method steps solve_ms scd\n"
            "rober   BDF    100   300      5.71\n"
            "rober   LSODA  90    36       -\n"
            "hires   BDF    80    190      7.11\n");
  dir.write("mine.txt", "problem solve_ms\nrober 3\n");
  dir.write("targets.yaml", R"(sections:
  - name: stiff
    baseline: against
    defaults: {key: solve_ms}
    digits: 1
    figures:
      - {figure: fastest, value: {file: scipy.txt, where: {problem: rober}}, baseline: {file: mine.txt, where: {problem: rober}},
         target: "ratio >= 10"}
      - {figure: bdf, value: {file: scipy.txt, where: {problem: rober, method: BDF}, best: max}}
      - {figure: dash, value: {file: scipy.txt, where: {problem: rober, method: LSODA}, key: scd}}
      - {figure: no row, value: {file: scipy.txt, where: {problem: vdpol}}}
      - {figure: no column, value: {file: scipy.txt, where: {problem: rober}, key: nlu}}
      - {figure: no file, value: {file: absent.txt, where: {problem: rober}}}
)");
  EXPECT_EQ(rendered(dir),
            "**stiff**\n"
            "\n"
            "| figure | value | against | ratio | target | met |\n"
            "|---|---:|---:|---:|---|---|\n"
            "| fastest | 36.0 | 3.0 | 12.00 | ratio >= 10 | yes |\n"
            "| bdf | 300.0 | | | | |\n"
            "| dash | not run | | | | |\n"
            "| no row | not run | | | | |\n"
            "| no column | not run | | | | |\n"
            "| no file | not run | | | | |\n");
}

// The README's performance table is the program's output over the recorded inputs it names, never retyped.
TEST(BenchReport, ReadmeTableIsTheRecordedReport) {
  std::ifstream in(std::string(BLOCKSIM_SOURCE_DIR) + "/README.md");
  std::stringstream readme;
  readme << in.rdbuf();
  const std::string text = readme.str();
  const std::string open = "<!-- bench_report --dir ", close = "<!-- /bench_report -->\n";
  const auto start = text.find(open);
  ASSERT_NE(start, std::string::npos) << "no " << open << "marker in README.md";
  const auto dir_end = text.find(" -->\n", start);
  ASSERT_NE(dir_end, std::string::npos);
  const std::string recorded = text.substr(start + open.size(), dir_end - start - open.size());
  const auto body = dir_end + 5;
  const auto end = text.find(close, body);
  ASSERT_NE(end, std::string::npos);
  const std::string source = BLOCKSIM_SOURCE_DIR;
  EXPECT_EQ(text.substr(body, end - body),
            render_report(source + "/bench/targets.yaml", source + "/" + recorded))
      << "regenerate it: build/bin/bench_report --dir " << recorded;
}

}  // namespace
}  // namespace blocksim
