#pragma once
// Fixed-capacity Eigen types of the robot library: sized at run time (n joints) but stored inline for up to
// kMaxJoints, so that vectors and matrices of joint size never touch the heap.
#include <Eigen/Dense>

namespace blocksim::robot {

inline constexpr int kMaxJoints = 6;

using VectorJ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;                        // n
using MatrixJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;  // n x n
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;  // 6 x n, [v; w]
using Pose = Eigen::Matrix4d;                                                 // homogeneous

// Inputs accept anything contiguous (VectorJ, VectorXd, Eigen::Map of a block's port) without a copy.
using JointIn = Eigen::Ref<const Eigen::VectorXd>;

}  // namespace blocksim::robot
