// The README's result tables are the studies' own reports (docs/results/*/report.md, written by `make demo`),
// copied in by scripts/readme_results.py: this fails when one was edited by hand or the reports changed
// without the README.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace blocksim {
namespace {

TEST(ReadmeResults, TablesAreTheShippedReports) {
  const std::string command =
      std::string("/usr/bin/python3 ") + BLOCKSIM_SOURCE_DIR + "/scripts/readme_results.py check 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string said;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) said += buffer;
  EXPECT_EQ(pclose(pipe), 0) << said;
  EXPECT_EQ(said, "");
}

}  // namespace
}  // namespace blocksim
