#include "robot/kinematics.hpp"

#include <cassert>

namespace blocksim::robot {

void fkine_all(const RobotModel& model, JointIn q, LinkFrames& frames) {
  assert(q.size() == model.n);
  frames.n = model.n;
  Pose T = model.base;
  for (int i = 0; i < model.n; ++i) {
    T = T * link_transform(model, i, q[i]);
    frames.link[static_cast<size_t>(i)] = T;
  }
  frames.tool = T * model.tool;
}

Pose fkine(const RobotModel& model, JointIn q) {
  if (model.generated != nullptr) {
    Pose T;
    model.generated->fkine(model, q.data(), T.data());
    return T;
  }
  LinkFrames fr;
  fkine_all(model, q, fr);
  return fr.tool;
}

Jacobian jacob0(const RobotModel& model, JointIn q) {
  LinkFrames fr;
  fkine_all(model, q, fr);
  const Eigen::Vector3d pe = fr.tool.topRightCorner<3, 1>();
  Jacobian J(6, model.n);
  for (int i = 0; i < model.n; ++i) {
    // Standard DH: joint i moves about z of frame i-1; modified DH: about z of frame i.
    const Pose& F = model.convention == Convention::Standard
                        ? (i == 0 ? model.base : fr.link[static_cast<size_t>(i - 1)])
                        : fr.link[static_cast<size_t>(i)];
    const Eigen::Vector3d z = F.block<3, 1>(0, 2), o = F.topRightCorner<3, 1>();
    if (model.links[static_cast<size_t>(i)].type == JointType::Revolute) {
      J.block<3, 1>(0, i) = z.cross(pe - o);
      J.block<3, 1>(3, i) = z;
    } else {
      J.block<3, 1>(0, i) = z;
      J.block<3, 1>(3, i).setZero();
    }
  }
  return J;
}

}  // namespace blocksim::robot
