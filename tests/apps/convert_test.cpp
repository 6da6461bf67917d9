// The log formats as a user meets them: `run --log-format` and a scope's `format:`, `metrics` reading every
// format alike, `convert` round trips to the same CSV bytes, and the errors of a bad format or path.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/run_blocksim.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

namespace fs = std::filesystem;
using testing::ProcessResult;
using testing::TempDir;

const char* const kDiagram = R"(name: conv
solver: {method: rk4, t_end: 1.0, dt: 0.001}
blocks:
  - {name: s, type: sine, params: {amplitude: [1, 2], frequency: [3, 0.5]}}
  - {name: step, type: step, params: {time: 0.2, final: 1}}
  - {name: arm, type: scope, params: {labels: ["q,1", q2]}}
  - {name: ref, type: scope, params: {format: h5, compression: 5}}
  - {name: v5, type: scope, params: {format: mat, mat_version: 5, file: old/v5.csv, labels: ["q,1", q2]}}
connections:
  - s -> arm
  - step -> ref
  - s -> v5
)";

ProcessResult run(const std::vector<std::string>& args, const TempDir& dir) {
  return testing::run_blocksim(args, testing::ProcessOptions().in(dir.path()));
}

TEST(LogFormatsCli, ScopesAndTheRunChooseTheFormat) {
  TempDir dir;
  dir.write("d.yaml", kDiagram);
  ProcessResult r = run({"run", "d.yaml", "--out", "csv", "-q"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir.file("csv/arm.csv")));
  EXPECT_TRUE(fs::exists(dir.file("csv/ref.h5")));     // its own format
  EXPECT_TRUE(fs::exists(dir.file("csv/old/v5.mat")));  // the extension follows it
  r = run({"run", "d.yaml", "--out", "mat", "--log-format", "mat"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("mat/arm.mat: 1001 rows"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir.file("mat/ref.h5"))) << "--log-format leaves a scope's own format";
  EXPECT_FALSE(fs::exists(dir.file("mat/arm.mat.partial")));
  // metrics reads the three alike
  const ProcessResult csv = run({"metrics", "csv/arm.csv", "--ref", "0"}, dir);
  ASSERT_EQ(csv.status, 0) << csv.err;
  for (const char* other : {"mat/arm.mat", "csv/old/v5.mat"}) {
    const ProcessResult m = run({"metrics", other, "--ref", "0"}, dir);
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(m.out, csv.out) << other;
  }
  const ProcessResult h5 = run({"metrics", "csv/ref.h5", "--ref", "1"}, dir);
  ASSERT_EQ(h5.status, 0) << h5.err;
  EXPECT_NE(h5.out.find("step.y"), std::string::npos) << h5.out;
}

TEST(LogFormatsCli, ConvertRoundTripsToTheSameCsvBytes) {
  TempDir dir;
  dir.write("d.yaml", kDiagram);
  ASSERT_EQ(run({"run", "d.yaml", "--out", "o", "-q"}, dir).status, 0);
  ASSERT_EQ(run({"convert", "o/arm.csv", "--to", "mat"}, dir).status, 0);
  ASSERT_EQ(run({"convert", "o/arm.mat", "--to", "h5", "--compression", "9"}, dir).status, 0);
  ASSERT_EQ(run({"convert", "o/arm.h5", "--to", "mat", "--mat-version", "5", "-o", "o/arm5.mat"}, dir).status, 0);
  const ProcessResult r = run({"convert", "o/arm5.mat", "--to", "csv", "-o", "o/back.csv"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "o/back.csv: 1001 rows\n");
  const std::string original = testing::read_file(dir.file("o/arm.csv"));
  ASSERT_FALSE(original.empty());
  EXPECT_EQ(testing::read_file(dir.file("o/back.csv")), original);
}

TEST(LogFormatsCli, BadFormatsAndPathsSayWhat) {
  TempDir dir;
  dir.write("d.yaml", kDiagram);
  ProcessResult r = run({"run", "d.yaml", "--out", "o", "--log-format", "hd5"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "<command line>: error: unknown log format 'hd5' (csv, mat or h5)\n"
                   "<command line>: note: did you mean 'h5'?\n");
  EXPECT_FALSE(fs::exists(dir.file("o")));
  r = run({"convert", "nothing.h5", "--to", "csv"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "nothing.h5: error: cannot open the file\n");
  dir.write("o2", "a file where the output folder should be");
  r = run({"run", "d.yaml", "--out", "o2/x", "--log-format", "h5"}, dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot write 'o2/x/"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace blocksim
