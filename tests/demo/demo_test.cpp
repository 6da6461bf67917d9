// Acceptance test of the main job: `QUICK=1 scripts/demo.sh` (what `QUICK=1 make demo` runs: the paper study
// and the real-arm study at their short budgets) produces well-formed metrics, reports and every figure. The
// real budget runs in `make demo`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/run_blocksim.hpp"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

using testing::read_file;

// Width and height of a PNG from its IHDR chunk (big-endian, bytes 16-23); (0, 0) if it is no PNG.
std::pair<unsigned, unsigned> png_size(const std::string& path) {
  const std::string data = read_file(path);
  if (data.size() < 24 || data.substr(0, 8) != "\x89PNG\r\n\x1a\n") return {0, 0};
  const auto be = [&](std::size_t at) {
    unsigned v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(data[at + k]);
    return v;
  };
  return {be(16), be(20)};
}

TEST(Demo, ShortBudgetPipelineProducesEveryOutput) {
  if (!testing::have_command("gnuplot") || !testing::have_command("dot")) {
    GTEST_SKIP() << "gnuplot and graphviz are needed for the figures";
  }
  testing::TempDir dir;
  const fs::path build = fs::path(BLOCKSIM_BINARY).parent_path().parent_path();
  const testing::ProcessResult r = testing::run_program(
      std::string(BLOCKSIM_SOURCE_DIR) + "/scripts/demo.sh", {build.string()},
      testing::ProcessOptions().in(BLOCKSIM_SOURCE_DIR).set_env("QUICK", "1").set_env("OUT", dir.path()));
  ASSERT_EQ(r.status, 0) << r.out << r.err;

  const auto paper = [&](const std::string& f) { return dir.file("paper/" + f); };
  std::istringstream metrics(read_file(paper("metrics.csv")));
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

  const std::string report = read_file(paper("report.md"));
  for (const char* part :
       {"## Link 1 (paper Table 2)", "## Link 3 (paper Table 4)", "| MSE |", "ISMC-PSO ours",
        "## Tuned parameters", "| `ctrl.kp[0]` |", "## Where ours is worse", "## The ordering",
        "## Robustness", "| payload (kg) |", "Short-budget run", "## Reasons that apply",
        "![](fig5_step.png)", "![](fig6_torque.png)"}) {
    EXPECT_NE(report.find(part), std::string::npos) << part;
  }
  // One picture per quantity, one panel per link: three rows of panels (Figure 5 two columns, the whole run
  // and its first second), 900 px wide and, by the layout's rule, 110 + 260 px a row tall.
  for (const char* fig : {"fig5_step.png", "fig6_torque.png", "fig7_error.png"}) {
    EXPECT_EQ(png_size(paper(fig)), std::make_pair(900u, 110u + 260u * 3)) << fig;
  }
  EXPECT_EQ(png_size(paper("fig8_convergence.png")), std::make_pair(900u, 540u));
  // The robustness sweeps: one row per payload 0..5 kg, every run ok.
  for (const char* c : {"pid", "smc", "ismc"}) {
    std::istringstream sweep(read_file(paper(std::string("robust/") + c + "/sweep.csv")));
    std::getline(sweep, line);
    EXPECT_EQ(line.substr(0, 12), "run,payload,") << c;
    int n = 0;
    while (std::getline(sweep, line)) {
      ++n;
      EXPECT_NE(line.find(",ok,"), std::string::npos) << c << ": " << line;
    }
    EXPECT_EQ(n, 6) << c;
  }
  for (const char* fig : {"fig2_plant.svg", "fig3_pid.svg", "fig4_ismc.svg", "smc.svg"}) {
    EXPECT_NE(read_file(paper(fig)).find("<svg"), std::string::npos) << fig;
  }
  // the study's inspector page (`blocksim inspect`), within the 20 MB
  const std::string inspector = read_file(paper("inspector.html"));
  EXPECT_NE(inspector.find("\"name\":\"runs/pid\""), std::string::npos);
  EXPECT_LT(inspector.size(), 20'000'000u);

  // The real-arm study: the contract's metrics header, nine rows, the brackets, and every output.
  const auto real = [&](const std::string& f) { return dir.file("real_arm/" + f); };
  std::istringstream real_metrics(read_file(real("metrics.csv")));
  std::getline(real_metrics, line);
  EXPECT_EQ(
      line,
      "controller,link,overshoot_pct,rise_time_s,settling_time_s,mse,final_error,peak_torque_nm,tau_limit_nm,"
      "chattering,mse_lower_bound,mse_open_loop_best");
  int real_rows = 0;
  while (std::getline(real_metrics, line)) {
    ++real_rows;
    // The drives apply at most their limit: peak_torque_nm <= tau_limit_nm (columns 8 and 9).
    const std::vector<std::string> cells = testing::csv_fields(line);
    ASSERT_EQ(cells.size(), 12u) << line;
    EXPECT_LE(std::stod(cells[7]), std::stod(cells[8])) << line;
    // Every achieved MSE lies above the certified lower bound.
    EXPECT_GT(std::stod(cells[5]), std::stod(cells[10])) << line;
  }
  EXPECT_EQ(real_rows, 9);
  const std::string real_report = read_file(real("report.md"));
  for (const char* part : {"## Link 1", "MSE / lower bound", "MSE / best open loop", "## Tuned parameters",
                           "open loop (yardstick)", "## Robustness", "## Tool position (Cartesian)"}) {
    EXPECT_NE(real_report.find(part), std::string::npos) << part;
  }
  for (const char* c : {"pid", "smc", "ismc"}) {
    EXPECT_FALSE(read_file(real(std::string("tune/") + c + "/best.yaml")).empty()) << c;
    EXPECT_FALSE(read_file(real(std::string("tune/") + c + "/convergence.csv")).empty()) << c;
  }
  for (const char* fig : {"fig5_step.png", "fig6_torque.png", "fig7_error.png"})
    EXPECT_EQ(png_size(real(fig)), std::make_pair(900u, 110u + 260u * 3)) << fig;
  EXPECT_EQ(png_size(real("fig8_convergence.png")), std::make_pair(900u, 540u));
  for (const char* fig : {"fig2_plant.svg", "fig3_pid.svg", "fig4_ismc.svg", "smc.svg"})
    EXPECT_NE(read_file(real(fig)).find("<svg"), std::string::npos) << fig;
}

}  // namespace
}  // namespace blocksim
