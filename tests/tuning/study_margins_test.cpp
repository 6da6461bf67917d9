// A study's margins section on the PD mass of docs/examples/study: the loop opened at the control force is
// L(s) = (kp + kd s) / (m s^2), whose gain crossover solves m^2 w^4 = kp^2 + kd^2 w^2 and whose phase margin is
// atan(kd w / kp); its phase stays above -180 deg, so there is no gain margin. Checked against those closed
// forms with the tuned kp and kd the study wrote.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include "tests/support/run_blocksim.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim::testing {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

double tuned(const std::string& best, const std::string& name) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(best, m, std::regex("(^|\n)\"?" + name + "\"?: ([^\n]+)"))) << best;
  return std::stod(m[2]);
}

// The PD mass's study: its diagram and tuning copied into a temporary folder, and a study spec there with
// the one head (7 lines, so a section after it starts on line 8) and a section each test writes.
class StudyMargins : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path src = fs::path(BLOCKSIM_SOURCE_DIR) / "docs/examples/study";
    for (const char* f : {"pd.yaml", "tune.yaml"}) fs::copy_file(src / f, fs::path(dir.path()) / f);
  }
  // study.yaml: the head, then `rest`.
  void write_study(const std::string& rest) const {
    std::ofstream(dir.path() + "/study.yaml") << R"(study: margins
links: 1
controllers:
  - {name: PD, id: pd, tune: tune.yaml, diagram: pd.yaml}
signals:
  position: {file: resp.csv, column: "x{i}", reference: "x{i}_ref"}
  torque:   {file: force.csv, column: "f{i}"}
)" << rest;
  }
  // `blocksim study` on study.yaml, quick, into out/.
  ProcessResult run_study() const {
    return run_blocksim({"study", dir.path() + "/study.yaml", "--out", dir.path() + "/out", "--quick", "-q"});
  }
  TempDir dir;
};

TEST_F(StudyMargins, PdMassLoopMatchesItsClosedForm) {
  const std::string margins = R"(margins:
  loop: u.y
  poses: [{name: rest, at: 0}, {name: end, at: 4, set: ["m=1"]}]
  controllers: [PD]
)";
  const std::string quick = "quick: {particles: 3, iterations: 2}\n";
  write_study(margins + "figure: false\n" + quick);
  auto r = run_study();
  ASSERT_EQ(r.status, 2) << r.err;  // the stray top-level `figure` key: an error naming it
  EXPECT_NE(r.err.find("figure"), std::string::npos) << r.err;
  write_study(margins + quick);
  r = run_study();
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string best = read(dir.path() + "/out/tune/pd/best.yaml");
  const double kp = tuned(best, "kp"), kd = tuned(best, "kd"), m = 1;
  const double wc = std::sqrt((kd * kd + std::sqrt(kd * kd * kd * kd + 4 * m * m * kp * kp)) / (2 * m * m));
  const double pm = std::atan(kd * wc / kp) * 180 / std::numbers::pi;
  const std::string report = read(dir.path() + "/out/report.md");
  for (const char* pose : {"rest", "end"}) {
    std::smatch row;
    ASSERT_TRUE(std::regex_search(report, row, std::regex(std::string("\\| PD \\| ") + pose +
                                                          " \\| 1 \\| ([^|]+) \\| ([^|]+) \\| ([^|]+) \\| ([^|]+) \\| ([^|]+) \\|")))
        << report;
    EXPECT_EQ(row[1].str(), "∞") << "no phase crossover: no gain margin";
    EXPECT_NEAR(std::stod(row[3]), pm, 5e-4 * pm) << pose;  // the table's four digits
    EXPECT_NEAR(std::stod(row[4]), wc, 5e-4 * wc) << pose;
    EXPECT_NEAR(std::stod(row[5]), 1000 * pm * std::numbers::pi / 180 / wc, 5e-4 * 1000 * pm / wc) << pose;
  }
}

// A margins section naming a controller the study does not have, or a pose before t = 0: FILE:LINE:COL errors.
TEST_F(StudyMargins, BadSectionsAreErrorsNamingWhatToChange) {
  const std::pair<const char*, const char*> cases[] = {
      {"margins: {loop: u.y, poses: [{name: rest, at: 0}], controllers: [PID]}\n", "no controller named 'PID'"},
      {"margins: {loop: u.y, poses: [{name: rest, at: -1}], controllers: [PD]}\n", "'at' must be >= 0"},
      {"margins: {loop: u.y, controllers: [PD]}\n", "margins needs 'poses'"}};
  for (const auto& [section, message] : cases) {
    write_study(section);
    const auto r = run_study();
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("study.yaml:8:"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace blocksim::testing
