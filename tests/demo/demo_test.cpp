// Acceptance test of the main job: the paper study (diagrams/puma560/paper_study.yaml) at its short budget
// (`blocksim study --quick`, what `QUICK=1 make demo` runs) produces well-formed metrics, a report and every
// figure. The real budget runs in `make demo`.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(Demo, ShortBudgetPipelineProducesEveryOutput) {
  if (std::system("command -v gnuplot >/dev/null 2>&1 && command -v dot >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "gnuplot and graphviz are needed for the figures";
  }
  testing::TempDir dir;
  const std::string cmd = "cd '" + std::string(BLOCKSIM_SOURCE_DIR) + "' && '" + BLOCKSIM_BINARY +
                          "' study diagrams/puma560/paper_study.yaml --quick --out '" + dir.path() + "' > '" +
                          dir.file("log") + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read(dir.file("log"));

  std::istringstream metrics(read(dir.file("metrics.csv")));
  std::string line;
  std::getline(metrics, line);
  EXPECT_EQ(
      line,
      "controller,link,overshoot_pct,rise_time_s,settling_time_s,mse,final_error,peak_torque_nm,chattering");
  int rows = 0;
  while (std::getline(metrics, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 8) << line;
    EXPECT_TRUE(line.rfind("PID-PSO,", 0) == 0 || line.rfind("SMC-PSO,", 0) == 0 ||
                line.rfind("ISMC-PSO,", 0) == 0)
        << line;
    std::istringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ','), std::getline(cells, cell, ',');
    for (int c = 2; c < 9 && std::getline(cells, cell, ','); ++c) {
      EXPECT_FALSE(cell.empty()) << line;
      if (cell != "nan") {
        EXPECT_NO_THROW((void)std::stod(cell)) << line;
      }
    }
  }
  EXPECT_EQ(rows, 9);

  const std::string report = read(dir.file("report.md"));
  for (const char* part : {"## Link 1 (paper Table 2)", "## Link 3 (paper Table 4)", "| MSE |",
                           "ISMC-PSO ours", "## Tuned parameters", "| `ctrl.kp[0]` |",
                           "## Where ours is worse", "## The ordering", "## Robustness", "| payload (kg) |",
                           "Short-budget run", "## Reasons that apply", "![](fig6_torque_link3.png)"}) {
    EXPECT_NE(report.find(part), std::string::npos) << part;
  }
  for (const char* fig :
       {"fig5_step_link1.png", "fig5_step_link2.png", "fig5_step_link3.png", "fig6_torque_link1.png",
        "fig6_torque_link2.png", "fig6_torque_link3.png", "fig7_error_link1.png", "fig7_error_link2.png",
        "fig7_error_link3.png", "fig8_convergence.png"}) {
    EXPECT_EQ(read(dir.file(fig)).substr(0, 8), "\x89PNG\r\n\x1a\n") << fig;
  }
  // The robustness sweeps: one row per payload 0..5 kg, every run ok.
  for (const char* c : {"pid", "smc", "ismc"}) {
    std::istringstream sweep(read(dir.file(std::string("robust/") + c + "/sweep.csv")));
    std::getline(sweep, line);
    EXPECT_EQ(line.substr(0, 12), "run,payload,") << c;
    int n = 0;
    while (std::getline(sweep, line)) {
      ++n;
      EXPECT_NE(line.find(",ok,"), std::string::npos) << c << ": " << line;
    }
    EXPECT_EQ(n, 6) << c;
  }
  for (const char* fig : {"fig2_plant.svg", "fig3_pid.svg", "fig4_ismc.svg"}) {
    EXPECT_NE(read(dir.file(fig)).find("<svg"), std::string::npos) << fig;
  }
}

}  // namespace
}  // namespace blocksim
