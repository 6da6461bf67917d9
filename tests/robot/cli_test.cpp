// `blocksim robot`: output format (rows of comma-separated shortest round-trip numbers, nothing else on
// stdout) and exit status 2 with a message for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_blocksim.hpp"

namespace {

using blocksim::testing::ProcessOptions;
using blocksim::testing::ProcessResult;
using blocksim::testing::run_blocksim;

// Runs `blocksim robot` with `args` (words split at spaces) from the source tree (so MODEL names resolve);
// stderr is left out of `out` unless wanted.
ProcessResult run(const std::string& args, bool with_stderr = false) {
  std::vector<std::string> argv = {"robot"};
  std::istringstream words(args);
  for (std::string w; words >> w;) argv.push_back(w);
  ProcessResult r = run_blocksim(argv, ProcessOptions().in(BLOCKSIM_SOURCE_DIR));
  if (with_stderr) r.out += r.err;
  return r;
}

TEST(RobotCli, FkineAtQz) {
  // Robotics Toolbox (MATLAB wiki "Arm robot examples"): p560.fkine(qz) = [1 0 0 0.4521; 0 1 0 -0.15; 0 0 1
  // 0.4318].
  const ProcessResult r = run("puma560 fkine --q qz");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "1,0,0,0.4521\n0,1,0,-0.15005\n0,0,1,0.4318\n0,0,0,1\n");
}

TEST(RobotCli, VectorsAreOneRowAndValuesAcceptAngles) {
  const ProcessResult a = run("puma560 gravload --q 0,pi/4,pi,0,45deg,0");
  const ProcessResult b = run("puma560 gravload --q qn");
  EXPECT_EQ(a.status, 0);
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(std::count(a.out.begin(), a.out.end(), '\n'), 1);
  EXPECT_EQ(std::count(a.out.begin(), a.out.end(), ','), 5);
}

TEST(RobotCli, IkineRoundTripThroughFkine) {
  const ProcessResult t = run("puma560 fkine --q 0.1,0.5,-0.3,0.4,0.6,-0.2");
  ASSERT_EQ(t.status, 0);
  std::string flat = t.out;
  std::replace(flat.begin(), flat.end(), '\n', ',');
  flat.pop_back();
  for (const char* cfg : {"lun", "rdf"}) {
    const ProcessResult q = run("puma560 ikine --config " + std::string(cfg) + " --T " + flat);
    ASSERT_EQ(q.status, 0) << cfg;
    std::string qs = q.out;
    qs.pop_back();
    const ProcessResult back = run("puma560 fkine --q " + qs);
    ASSERT_EQ(back.status, 0);
    // Same pose, to the printed precision (round trip is shortest-exact, so only the IK error remains).
    std::stringstream s1(t.out), s2(back.out);
    std::string x, y;
    while (std::getline(s1, x, ',') && std::getline(s2, y, ','))
      EXPECT_NEAR(std::stod(x), std::stod(y), 1e-9);
  }
}

TEST(RobotCli, BadInputExitsTwoWithMessage) {
  for (const char* args :
       {"nosuchrobot fkine --q 0", "puma560 fkin --q qz", "puma560 fkine --q 1,2", "puma560 fkine --q qx",
        "puma560 fkine", "puma560 ikine --T 1 0 0 2 0 1 0 0 0 0 1 0 0 0 0 1", "puma560 ikine --T 1 2 3",
        "puma560 ikine --config lux --T 1 0 0 0.5 0 1 0 0.2 0 0 1 0.3 0 0 0 1"}) {
    const ProcessResult r = run(args, true);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.out.find("error:"), std::string::npos) << args << ": " << r.out;
  }
  // stdout stays empty on error
  EXPECT_EQ(run("puma560 fkin --q qz").out, "");
}

TEST(RobotCli, RigidLeavesDriveOut) {
  const ProcessResult full = run("puma560 inertia --q qn");
  const ProcessResult rigid = run("puma560 inertia --q qn --rigid");
  ASSERT_EQ(full.status, 0);
  ASSERT_EQ(rigid.status, 0);
  const double m66 = std::stod(full.out.substr(full.out.rfind(',') + 1));
  const double r66 = std::stod(rigid.out.substr(rigid.out.rfind(',') + 1));
  EXPECT_NEAR(m66 - r66, 33e-6 * 76.686 * 76.686, 1e-12);  // G^2 Jm of joint 6
}

}  // namespace
