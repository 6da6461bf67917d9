// Robot file loading: the shipped files load, and each kind of mistake is an InputError at its file:line:col.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "tests/robot/robot_test_helpers.hpp"
#include "tests/support/error_text.hpp"

namespace blocksim::robot {
namespace {

const char* kGood = R"(name: two
convention: standard
links:
  - {a: 1, alpha: pi/2, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0.5, alpha: -90deg, d: 0.2, offset: 0.1, qlim: [-pi, 3*pi/4], mass: 2, inertia: [[0.2, 0, 0], [0, 0.2, 0], [0, 0, 0.3]]}
configurations:
  home: [0, pi/2]
)";

// Loads `text` expecting an InputError; returns it.
InputError error_of(const std::string& text) {
  try {
    load_robot_yaml(text, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError({}, "");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Loader, ShippedModels) {
  const RobotModel& p = testing::puma560();
  EXPECT_EQ(p.name, "puma560");
  EXPECT_EQ(p.n, 6);
  EXPECT_EQ(p.convention, Convention::Standard);
  EXPECT_EQ(p.config_names(), (std::vector<std::string>{"qz", "qr", "qs", "qn"}));
  EXPECT_DOUBLE_EQ(p.links[0].alpha, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(p.links[1].qmax, 225 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(p.links[0].tc_neg, -0.435);
  EXPECT_EQ(testing::puma560_paper().convention, Convention::Modified);
}

TEST(Loader, ValuesAndAngleForms) {
  const RobotModel m = load_robot_yaml(kGood, "good.yaml");
  EXPECT_EQ(m.n, 2);
  EXPECT_DOUBLE_EQ(m.links[1].alpha, -std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(m.links[1].qmax, 3 * std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(m.links[1].offset, 0.1);
  EXPECT_DOUBLE_EQ(m.links[1].inertia(2, 2), 0.3);
  EXPECT_DOUBLE_EQ((*m.config("home"))[1], std::numbers::pi / 2);
  EXPECT_EQ(m.config("nope"), nullptr);
}

TEST(Loader, InertiaSixVectorIsToolboxOrder) {
  // [Ixx Iyy Izz Ixy Iyz Ixz]
  const RobotModel m =
      load_robot_yaml("links:\n  - {mass: 1, inertia: [1, 2, 2.5, 0.1, 0.2, 0.3]}\n", "x.yaml");
  const Eigen::Matrix3d& I = m.links[0].inertia;
  EXPECT_EQ(I(0, 1), 0.1);
  EXPECT_EQ(I(1, 2), 0.2);
  EXPECT_EQ(I(0, 2), 0.3);
  EXPECT_EQ(I(2, 0), 0.3);
  EXPECT_EQ(m.name, "x");  // defaults to the file name
}

TEST(Loader, UnknownKeyWithSuggestionAndPosition) {
  const InputError e = error_of(replace(kGood, "mass: 2", "mas: 2"));
  EXPECT_EQ(e.loc().file, "bad.yaml");
  EXPECT_EQ(e.loc().line, 5);
  EXPECT_EQ(e.loc().col, 71);
  EXPECT_NE(std::string(e.what()).find("unknown key 'mas'"), std::string::npos);
  ASSERT_EQ(e.notes().size(), 1u);
  EXPECT_EQ(e.notes()[0], "did you mean 'mass'?");
  const InputError top = error_of(replace(kGood, "convention:", "convension:"));
  EXPECT_EQ(top.loc().line, 2);
  EXPECT_EQ(top.loc().col, 1);
  ASSERT_EQ(top.notes().size(), 1u);
  EXPECT_EQ(top.notes()[0], "did you mean 'convention'?");
}

TEST(Loader, Rejections) {
  struct Case {
    std::string text, message;
    int line;
  };
  const std::vector<Case> cases = {
      {"name: x\nlinks: []\n", "non-empty", 2},
      {"name: x\n", "missing 'links'", 1},
      {replace(kGood, "a: 1,", "a: .nan,"), "finite", 4},
      {replace(kGood, "a: 1,", "a: .inf,"), "finite", 4},
      {replace(kGood, "a: 1,", "a: one,"), "expected a number", 4},
      {replace(kGood, "mass: 1,", "mass: -1,"), "mass must be >= 0", 4},
      {replace(kGood, "[0, 0.2, 0]", "[0.1, 0.2, 0]"), "not symmetric", 5},
      {replace(kGood, "[0.1, 0.1, 0.1]", "[0.1, -0.1, 0.1]"), "positive semi-definite", 4},
      {replace(kGood, "[0.1, 0.1, 0.1]", "[0.1, 0.1, 0.3]"), "triangle inequality", 4},
      {replace(kGood, "alpha: pi/2", "alpha: pi/0"), "expected an angle", 4},
      {replace(kGood, "qlim: [-pi, 3*pi/4]", "qlim: [1, -1]"), "lower < upper", 5},
      {replace(kGood, "home: [0, pi/2]", "home: [0]"), "expected 2 numbers", 7},
      {replace(kGood, "convention: standard", "convention: craig"), "convention must be", 2},
      {replace(kGood, "{a: 1,", "{type: spherical, a: 1,"), "type must be", 4},
      {replace(kGood, "{a: 1,", "{G: 0, a: 1,"), "gear ratio", 4},
      {replace(kGood, "{a: 1,", "{Tc: [-0.1, 0.1], a: 1,"), "oppose motion", 4},
      {replace(kGood, "{a: 1,", "{theta: 0.3, a: 1,"), "use 'offset'", 4},
      {"links:\n  - {}\n  - {}\n  - {}\n  - {}\n  - {}\n  - {}\n  - {}\n", "at most 6 joints", 2},
      {"links: [\n", "", 0},  // YAML syntax error: reported with the parser's position
      {replace(kGood, "{a: 1,", "{tau_max: 0, a: 1,"), "tau_max must be > 0", 4},
      {replace(kGood, "{a: 1,", "{tau_max: -5, a: 1,"), "tau_max must be > 0", 4},
      {replace(kGood, "{a: 1,", "{tau_max: lots, a: 1,"), "expected a number", 4},
      {replace(kGood, "{a: 1,", "{encoder_counts: 0, a: 1,"), "whole number >= 1", 4},
      {replace(kGood, "{a: 1,", "{encoder_counts: 1000.5, a: 1,"), "whole number >= 1", 4},
      {replace(kGood, "{a: 1,", "{encoder_counts: -4000, a: 1,"), "whole number >= 1", 4},
  };
  for (const auto& c : cases) {
    const InputError e = error_of(c.text);
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.formatted() << "\nfor:\n"
                                                                        << c.text;
    if (c.line > 0) {
      EXPECT_EQ(e.loc().line, c.line) << e.formatted();
    }
    EXPECT_EQ(e.loc().file, "bad.yaml");
  }
}

// Drive data: the PUMA file's limits and encoders; a file without them is unlimited and exact; an error is
// at the value's own line and column.
TEST(Loader, DriveLimitsAndEncoders) {
  const RobotModel& p = testing::puma560();
  const double tau_max[] = {97.6, 186.4, 89.4, 24.2, 20.1, 21.3};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(p.links[static_cast<size_t>(i)].tau_max, tau_max[i]) << i;
    EXPECT_EQ(p.links[static_cast<size_t>(i)].encoder_counts, 4000) << i;
  }
  // Joint 1: 2 pi / (4000 * 62.6111) rad, about 2.5e-5.
  EXPECT_DOUBLE_EQ(encoder_resolution(p.links[0]), 2 * std::numbers::pi / (4000 * 62.6111));
  EXPECT_NEAR(encoder_resolution(p.links[0]), 2.508814e-5, 1e-11);
  const RobotModel m = load_robot_yaml(kGood, "good.yaml");
  EXPECT_EQ(m.links[0].tau_max, std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.links[0].encoder_counts, 0);
  EXPECT_EQ(encoder_resolution(m.links[0]), 0.0);
  for (int i = 0; i < testing::puma560_paper().n; ++i) {  // the paper gives no drive data
    EXPECT_EQ(testing::puma560_paper().links[static_cast<size_t>(i)].tau_max,
              std::numeric_limits<double>::infinity());
  }
  const InputError e = error_of(replace(kGood, "d: 0.2,", "d: 0.2, tau_max: -1,"));
  EXPECT_EQ(e.loc().line, 5);
  EXPECT_EQ(e.loc().col, 46);
  EXPECT_EQ(e.formatted().substr(0, 14), "bad.yaml:5:46:") << e.formatted();
}

// The model variants keep the drive data of the joints they drive.
TEST(Loader, VariantsKeepDriveData) {
  const RobotModel& p = testing::puma560();
  for (const RobotModel& v :
       {reduced(p, 3, VectorJ::Zero(3)), with_payload(p, 2.0), rigid_only(p), without_friction(p)}) {
    for (int i = 0; i < v.n; ++i) {
      EXPECT_EQ(v.links[static_cast<size_t>(i)].tau_max, p.links[static_cast<size_t>(i)].tau_max) << v.name;
      EXPECT_EQ(v.links[static_cast<size_t>(i)].encoder_counts, 4000) << v.name;
    }
  }
  const RobotModel r = reduced(p, 3, VectorJ::Zero(3));
  EXPECT_EQ(r.links[3].tau_max, std::numeric_limits<double>::infinity());  // locked joints: no drive
  EXPECT_EQ(r.links[3].encoder_counts, 0);
}

TEST(Loader, LumpedSkipsOnlyTheTriangleCheck) {
  EXPECT_NO_THROW(load_robot_yaml(
      replace(kGood, "inertia: [0.1, 0.1, 0.1]", "inertia: [0.1, 0.1, 0.3], lumped: true"), "ok.yaml"));
  const InputError e =
      error_of(replace(kGood, "inertia: [0.1, 0.1, 0.1]", "inertia: [0.1, -0.1, 0.3], lumped: true"));
  EXPECT_NE(std::string(e.what()).find("positive semi-definite"), std::string::npos);
}

TEST(Loader, MissingFile) {
  EXPECT_EQ(blocksim::testing::error_text([] { load_robot("/nonexistent/robot.yaml"); }),
            "/nonexistent/robot.yaml: error: cannot open file: No such file or directory");
}

TEST(Loader, ResolveNames) {
  const std::vector<std::string> dirs = {"/nonexistent", BLOCKSIM_SOURCE_DIR "/diagrams/robots"};
  EXPECT_EQ(resolve_robot("puma560", dirs), BLOCKSIM_SOURCE_DIR "/diagrams/robots/puma560.yaml");
  EXPECT_EQ(resolve_robot("puma560.yaml", dirs), BLOCKSIM_SOURCE_DIR "/diagrams/robots/puma560.yaml");
  EXPECT_EQ(resolve_robot("puma", dirs), "");
  const auto names = robot_names(BLOCKSIM_SOURCE_DIR "/diagrams/robots");
  EXPECT_NE(std::find(names.begin(), names.end(), "puma560_paper"), names.end());
}

}  // namespace
}  // namespace blocksim::robot
