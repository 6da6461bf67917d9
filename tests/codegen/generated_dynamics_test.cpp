// The compiled dynamics against the generic kernels they were generated from (the reference): every
// function (rne, gravload, C qd + g, inertia, fdyn, fkine), every shipped robot file, every joint count, over
// random states and over the model variants a diagram builds from one file (locked wrist, payload, mass
// scale, friction, rigid bodies).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "codegen/generated_models.hpp"
#include "robot/robot.hpp"
#include "robot/variant.hpp"

namespace blocksim::codegen {
namespace {

namespace fs = std::filesystem;
using robot::MatrixJ;
using robot::RobotModel;
using robot::VectorJ;

std::vector<std::string> shipped_robot_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(BLOCKSIM_SOURCE_DIR) / "diagrams" / "robots"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

VectorJ uniform(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  VectorJ v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

// Error relative to the size of the reference result (components near zero are compared at that scale).
double relative_error(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want) {
  return (got - want).cwiseAbs().maxCoeff() / std::max(1.0, want.cwiseAbs().maxCoeff());
}

// The variants a diagram may build from one file with n driven joints; use_generated_dynamics must accept
// every one (their geometry is the file's; only the last link's inertia and the drives change).
std::vector<RobotModel> variants(const RobotModel& full, int n, std::mt19937& rng) {
  std::vector<RobotModel> out;
  for (int k = 0; k < 4; ++k) {
    robot::ModelVariant v;
    v.n = n;
    v.locked = uniform(rng, full.n - n, -2, 2);
    v.payload = k == 0 ? 0.0 : 5.0 * k;
    v.mass_scale = k == 2 ? 1.3 : 1.0;
    v.friction_scale = k == 3 ? 0.0 : 1.0 + 0.2 * k;
    v.rigid = k == 1;
    out.push_back(robot::make_variant(full, v));
  }
  return out;
}

TEST(GeneratedDynamics, AgreesWithTheGenericKernelsOnEveryShippedModel) {
  std::mt19937 rng(7);
  robot::Workspace ws;
  int checked = 0;
  for (const std::string& file : shipped_robot_files()) {
    const RobotModel full = robot::load_robot(file);
    for (int n = 1; n <= full.n; ++n) {
      for (const RobotModel& generic : variants(full, n, rng)) {
        RobotModel fast = generic;
        ASSERT_TRUE(use_generated_dynamics(fast)) << file << ", " << n << " joints";
        ASSERT_EQ(generic.generated, nullptr);
        double worst = 0;
        for (int s = 0; s < 10000 / 4 / full.n; ++s) {
          const VectorJ q = uniform(rng, n, -3.2, 3.2), qd = uniform(rng, n, -4, 4);
          const VectorJ qdd = uniform(rng, n, -20, 20), tau = uniform(rng, n, -50, 50);
          worst = std::max(
              worst, relative_error(robot::rne(fast, ws, q, qd, qdd), robot::rne(generic, ws, q, qd, qdd)));
          worst =
              std::max(worst, relative_error(robot::gravload(fast, ws, q), robot::gravload(generic, ws, q)));
          worst = std::max(
              worst, relative_error(robot::nonlinear(fast, ws, q, qd), robot::nonlinear(generic, ws, q, qd)));
          worst =
              std::max(worst, relative_error(robot::inertia(fast, ws, q), robot::inertia(generic, ws, q)));
          worst = std::max(worst, relative_error(robot::fkine(fast, q), robot::fkine(generic, q)));
          VectorJ a_fast, a_generic;
          ASSERT_TRUE(robot::fdyn(fast, ws, q, qd, tau, a_fast));
          ASSERT_TRUE(robot::fdyn(generic, ws, q, qd, tau, a_generic));
          worst = std::max(worst, relative_error(a_fast, a_generic));
          ++checked;
        }
        EXPECT_LE(worst, 1e-12) << file << ", " << n << " joints";
      }
    }
  }
  EXPECT_GE(checked, 10000);
}

TEST(GeneratedDynamics, OnlyForTheGeometryAndZeroTermsItWasGeneratedFor) {
  const std::string file = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml";
  RobotModel other_twist = robot::load_robot(file);
  other_twist.links[3].alpha += 1e-9;
  robot::finalize(other_twist);
  EXPECT_FALSE(use_generated_dynamics(other_twist));
  EXPECT_EQ(other_twist.generated, nullptr);

  // Link 1 of the PUMA has no mass and no first moment: the code dropped them, so a model that has them
  // must not use it.
  RobotModel heavier = robot::load_robot(file);
  heavier.links[0].mass = 1.0;
  heavier.links[0].com = Eigen::Vector3d(0.1, 0, 0);
  robot::finalize(heavier);
  EXPECT_FALSE(use_generated_dynamics(heavier));

  RobotModel moved_gravity = robot::load_robot(file);
  moved_gravity.gravity = Eigen::Vector3d(0, 0, -1.62);  // on the Moon
  robot::finalize(moved_gravity);
  EXPECT_FALSE(use_generated_dynamics(moved_gravity));
}

TEST(GeneratedDynamics, FinalizeForgetsTheCode) {
  RobotModel m = robot::load_robot(std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml");
  ASSERT_TRUE(use_generated_dynamics(m));
  robot::finalize(m);
  EXPECT_EQ(m.generated, nullptr);
}

TEST(GeneratedDynamics, NoForwardDynamicsWithoutInertiaAsTheGenericKernels) {
  // Massless links and no motors: M(q) = 0, which has no Cholesky factor; both paths must say so.
  const RobotModel full =
      robot::load_robot(std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams/robots/puma560.yaml");
  robot::ModelVariant v;
  v.n = 6;
  v.mass_scale = 0;
  v.rigid = true;
  RobotModel generic = robot::make_variant(full, v), fast = generic;
  ASSERT_TRUE(use_generated_dynamics(fast));
  robot::Workspace ws;
  const VectorJ z = VectorJ::Zero(6);
  VectorJ qdd;
  EXPECT_FALSE(robot::fdyn(generic, ws, z, z, z, qdd));
  EXPECT_FALSE(robot::fdyn(fast, ws, z, z, z, qdd));
}

}  // namespace
}  // namespace blocksim::codegen
