// What `blocksim inspect` finds and writes: the runs of a study-like folder, the page's size for a scope of
// 10^7 rows, the text pieces of its JSON, and the bad inputs (FILE:LINE:COL, exit 2).
#include <gtest/gtest.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "inspect/discover.hpp"
#include "inspect/json_text.hpp"
#include "inspect/page_writer.hpp"
#include "tests/support/run_blocksim.hpp"
#include "tests/support/temp_dir.hpp"
#include "util/input_error.hpp"

namespace blocksim::inspect {
namespace {

using testing::TempDir;

const char* kScope = "t,q1[rad],q2[rad]\n0,0,0\n0.5,1,2\n1,2,4\n";

// A study's output folder as `blocksim study` lays it out.
void write_study(const TempDir& dir) {
  dir.write("study/runs/pid/joints.csv", kScope);
  dir.write("study/runs/pid/joint_metrics.csv", "column,mse\nq1,0.5\n");  // not a scope
  dir.write("study/runs/smc/joints.csv", kScope);
  dir.write("study/tune/pid/best.yaml", "# objective 1\n\"ctrl.kp[0]\": 3000\nki: 0.5\n");
  dir.write("study/tune/pid/convergence.csv", "iteration,best,mean\n1,2,3\n2,1,2\n");
  dir.write("study/tune/pid/scenario_1/joints.csv", kScope);
  dir.write("study/metrics.csv", "controller,link,mse\nPID-PSO,1,0.5\n\"SMC, tuned\",1,0.25\n");
  dir.write("study/report.md", "# report\n");
}

TEST(InspectDiscover, FindsTheRunsTuningsAndMetricsOfAStudy) {
  TempDir dir;
  write_study(dir);
  const Sources s = discover({dir.file("study")});
  ASSERT_EQ(s.scopes.size(), 3u);
  EXPECT_EQ(s.scopes[0].run, "runs/pid");
  EXPECT_EQ(s.scopes[0].scope, "joints");
  EXPECT_EQ(s.scopes[1].run, "runs/smc");
  EXPECT_EQ(s.scopes[2].run, "tune/pid/scenario_1");
  ASSERT_EQ(s.metrics.size(), 1u);
  ASSERT_EQ(s.tunings.size(), 1u);
  EXPECT_EQ(s.tunings[0].name, "tune/pid");
  EXPECT_FALSE(s.tunings[0].best_yaml.empty());
  EXPECT_FALSE(s.tunings[0].convergence_csv.empty());

  const std::string json = page_data_json(s, {});
  EXPECT_NE(json.find("\"name\":\"q1\",\"unit\":\"rad\",\"header\":\"q1[rad]\""), std::string::npos) << json;
  EXPECT_NE(json.find("[\"ctrl.kp[0]\",\"3000\"]"), std::string::npos) << json;
  EXPECT_NE(json.find("[\"SMC, tuned\",\"1\",\"0.25\"]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"columns\":[[1,2],[2,1],[3,2]]"), std::string::npos) << json;
}

TEST(InspectDiscover, NamesRunsByTheirPathWhenSeveralPathsAreGiven) {
  TempDir dir;
  dir.write("a/joints.csv", kScope);
  dir.write("b/joints.csv", kScope);
  const Sources s = discover({dir.file("a"), dir.file("b"), dir.file("a/joints.csv")});
  ASSERT_EQ(s.scopes.size(), 3u);
  EXPECT_EQ(s.scopes[0].run, "a");
  EXPECT_EQ(s.scopes[1].run, "b");
  EXPECT_EQ(s.scopes[2].run, "a");
  EXPECT_EQ(s.scopes[2].scope, "joints (2)");  // the same file twice stays two signals
}

TEST(InspectDiscover, RefusesAFolderWithoutScopes) {
  TempDir dir;
  dir.write("empty/metrics.csv", "controller,mse\nPID,1\n");
  try {
    discover({dir.file("empty")});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(dir.relative(e.formatted()).rfind("empty: error: no scope logs in this folder", 0), 0u) << e.formatted();
  }
  EXPECT_THROW(discover({dir.file("missing")}), InputError);
  EXPECT_THROW(discover({dir.file("empty/metrics.csv")}), InputError);  // a file that is not a scope
}

TEST(InspectPage, AMalformedScopeIsAnErrorAtItsLineAndColumn) {
  TempDir dir;
  dir.write("run/joints.csv", "t,q1\n0,1\n0.5,x\n");
  try {
    page_html(discover({dir.file("run")}), {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(dir.relative(e.formatted()), "run/joints.csv:3:5: error: 'x' is not a number");
  }
}

TEST(InspectPage, IsOneFileWithEverythingInlined) {
  TempDir dir;
  write_study(dir);
  const std::string page = page_html(discover({dir.file("study")}), {});
  EXPECT_EQ(page.find("@DATA@"), std::string::npos);
  EXPECT_EQ(page.find("/*@"), std::string::npos);
  EXPECT_EQ(page.find("sourceMappingURL"), std::string::npos);
  EXPECT_NE(page.find("Dygraph"), std::string::npos);
  // nothing is loaded from elsewhere: no src= or href= attributes at all
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

// A scope of 10^7 rows is embedded as its envelope: the page stays the size of 3840 buckets.
TEST(InspectPage, AScopeOfTenMillionRowsGivesAPageOfBoundedSize) {
  TempDir dir;
  const std::string path = dir.file("big/scope.csv");
  std::filesystem::create_directories(dir.file("big"));
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("t,y\n", f);
    char line[64];
    for (long r = 0; r < 10'000'000; ++r) {
      char* p = std::to_chars(line, line + 30, static_cast<double>(r) * 1e-6).ptr;
      *p++ = ',';
      p = std::to_chars(p, line + 62, std::sin(static_cast<double>(r) * 1e-4)).ptr;
      *p++ = '\n';
      std::fwrite(line, 1, static_cast<std::size_t>(p - line), f);
    }
    std::fclose(f);
  }
  const auto start = std::chrono::steady_clock::now();
  const std::string page = page_html(discover({dir.file("big")}), {});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // the page's own 0.2 MB (dygraphs, script, style) and 7680 points of float64 t and float32 y in base64
  const std::size_t data = (7680 * 8 + 2) / 3 * 4 + (7680 * 4 + 2) / 3 * 4;
  EXPECT_LT(page.size(), 300'000 + data);
  EXPECT_GT(page.size(), data);
  EXPECT_NE(page.find("\"rows\":10000000,\"reduced\":true"), std::string::npos);
  std::printf("10^7-row scope: page %zu bytes in %.2f s\n", page.size(), seconds);
}

TEST(InspectJson, Base64FollowsRfc4648) {
  const auto b64 = [](std::string_view s) {
    return base64({reinterpret_cast<const unsigned char*>(s.data()), s.size()});
  };
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
  const double one = 1.0;  // IEEE 754: 3ff0000000000000, little-endian bytes 00 .. 00 f0 3f
  EXPECT_EQ(base64_f64({&one, 1}), "AAAAAAAA8D8=");
  EXPECT_EQ(base64_f32({&one, 1}), "AACAPw==");  // 3f800000
}

TEST(InspectJson, StringsCannotEndTheScriptElement) {
  EXPECT_EQ(json_string("a</script>\"\\\n"), "\"a<\\/script>\\\"\\\\\\n\"");
  EXPECT_EQ(json_string(std::string("\x01", 1)), "\"\\u0001\"");
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(NAN), "null");
}

TEST(InspectCommand, WritesThePageAndRefusesBadInputWithExit2) {
  TempDir dir;
  dir.write("run/joints.csv", kScope);
  dir.write("bad/joints.csv", "t,q1\n0,1\n0.5\n");
  std::filesystem::create_directories(dir.file("none"));
  const auto ok = testing::run_blocksim({"inspect", "run", "-o", "page.html"}, testing::ProcessOptions().in(dir.path()));
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("page.html")));
  const auto bad = testing::run_blocksim({"inspect", "bad", "-o", "bad.html"}, testing::ProcessOptions().in(dir.path()));
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "bad/joints.csv:3:4: error: row has 1 cells, the header has 2 columns\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.html")));
  const auto none = testing::run_blocksim({"inspect", "none"}, testing::ProcessOptions().in(dir.path()));
  EXPECT_EQ(none.status, 2);
  EXPECT_EQ(none.err.rfind("none: error: no scope logs in this folder", 0), 0u) << none.err;
  const auto res = testing::run_blocksim({"inspect", "run", "--resolution", "0"}, testing::ProcessOptions().in(dir.path()));
  EXPECT_EQ(res.status, 2);
}

}  // namespace
}  // namespace blocksim::inspect
