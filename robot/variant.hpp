#pragma once
// The model a block believes in, made from a robot file's full model: the first n joints (the rest locked),
// links of another density, a payload, or rigid bodies only. A plant and a controller of one diagram may hold
// different variants of one file: that is how a model-mismatch study is written.
#include <string>

#include "robot/model.hpp"

namespace blocksim::robot {

struct ModelVariant {
  int n = 0;                  // driven joints: the first n of the robot's; 0 = all
  VectorJ locked;             // angles of the joints after the first n (size: robot's joints − n)
  double payload = 0;         // point mass (kg) at the tool frame
  double mass_scale = 1;      // multiplies every link's mass and inertia tensor (not the motors)
  bool rigid = false;         // no motor inertia, no friction
  double friction_scale = 1;  // multiplies viscous and Coulomb friction (an uncertain plant)

  // A text that differs whenever the variant does: the key under which a diagram shares one copy.
  std::string key() const;
};

// The transformations in this order: reduce to n joints, scale the links, add the payload, scale the
// friction, drop motors and friction (rigid).
RobotModel make_variant(const RobotModel& full, const ModelVariant& v);

}  // namespace blocksim::robot
