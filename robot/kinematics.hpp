#pragma once
// Forward kinematics and the geometric Jacobian, in the model's own DH convention and frames.
#include <array>

#include "robot/model.hpp"

namespace blocksim::robot {

struct LinkFrames {
  int n = 0;
  std::array<Pose, kMaxJoints> link;  // link[i]: world <- frame i+1 (the DH frame of link i+1)
  Pose tool;                          // world <- tool frame
};

// Every link frame and the tool frame at q (size n). Pure computation, no allocation.
void fkine_all(const RobotModel& model, JointIn q, LinkFrames& frames);

// World <- tool frame at q.
Pose fkine(const RobotModel& model, JointIn q);

// Geometric Jacobian in the world (base) frame: rows [vx vy vz wx wy wz] of the tool frame origin, as the
// Robotics Toolbox's jacob0.
Jacobian jacob0(const RobotModel& model, JointIn q);

}  // namespace blocksim::robot
