#pragma once
// Exact derivatives of the dynamics: the kernels of robot/kernels/ (the generic ones of robot/dynamics.hpp)
// run over forward-mode dual numbers (robot/dual.hpp), so each result is the derivative of the very
// arithmetic fdyn() / rne() do, to rounding, with no difference step to choose. For linearizing the arm
// about a state, Newton iterations and gradient-based tuning. A model's generated code (model.generated)
// is not used: the derivatives are always the generic kernels'.
//
// Coulomb friction is a step in qd: at a joint speed of exactly 0 it is not differentiable, and the result
// is the derivative of the branch taken there (no friction level: that of the viscous part alone). Away from
// 0 the friction levels are constants and contribute nothing.
#include "robot/model.hpp"

namespace blocksim::robot {

// qdd = fdyn(q, qd, tau) and its n x n Jacobians d qdd / d q, d qdd / d qd, d qdd / d tau (= M(q)^-1).
// Returns false, leaving the outputs unspecified, when M(q) is not positive definite.
bool fdyn_jacobian(const RobotModel& model, JointIn q, JointIn qd, JointIn tau, VectorJ& qdd,
                   MatrixJ& dqdd_dq, MatrixJ& dqdd_dqd, MatrixJ& dqdd_dtau);

// tau = rne(q, qd, qdd) and its n x n Jacobians d tau / d q, d tau / d qd, d tau / d qdd (= M(q)).
void rne_jacobian(const RobotModel& model, JointIn q, JointIn qd, JointIn qdd, VectorJ& tau, MatrixJ& dtau_dq,
                  MatrixJ& dtau_dqd, MatrixJ& dtau_dqdd);

}  // namespace blocksim::robot
