#pragma once
// The robot library: one include for everything (namespace blocksim::robot). Plain C++ over Eigen; knows
// nothing of diagrams. Typical use:
//
//   using namespace blocksim::robot;
//   const RobotModel puma = load_robot("diagrams/robots/puma560.yaml");
//   Workspace ws;                                  // one per thread
//   VectorJ q = *puma.config("qn"), qd = VectorJ::Zero(6), tau = VectorJ::Zero(6), qdd;
//   MatrixJ M = inertia(puma, ws, q);              // includes motor inertia G^2 Jm
//   VectorJ h = nonlinear(puma, ws, q, qd);        // C(q, qd) qd + g(q)
//   bool ok = fdyn(puma, ws, q, qd, tau, qdd);     // false if M is not positive definite
//   const RobotModel arm3 = reduced(puma, 3, VectorJ::Zero(3));   // first three joints, wrist locked at 0
#include "robot/dynamics.hpp"
#include "robot/dynamics_jacobian.hpp"
#include "robot/ik.hpp"
#include "robot/kinematics.hpp"
#include "robot/loader.hpp"
#include "robot/model.hpp"
#include "robot/types.hpp"
