#pragma once
// Rigid-body dynamics of the chain, M(q) qdd + C(q, qd) qd + g(q) + F(qd) = tau, where M includes the motor
// inertias G^2 Jm on its diagonal and F is the viscous + Coulomb friction of the drives (both part of the
// model; rigid_only() removes them). Recursive Newton-Euler for inverse dynamics, composite rigid bodies for
// M, and M + Cholesky for forward dynamics, all over fixed-size types in joint frames: no heap allocation,
// one sin/cos per joint per call. The algorithms are the templates of robot/kernels/, over doubles here; the
// code generator (codegen/generator/) runs the same templates over symbols, and dynamics_jacobian.hpp over
// dual numbers.
#include "robot/factors_memo.hpp"
#include "robot/kernels/joint_frames.hpp"
#include "robot/model.hpp"

namespace blocksim::robot {

// Per-thread scratch (Pinocchio's Data). Construct once (any model up to kMaxJoints), reuse for every call;
// never share one between threads. Its contents are internal.
struct Workspace {
  kernels::State<double> k;  // the joint frames and the recursions' scratch (robot/kernels/)
  MatrixJ M;                 // inertia matrix / its Cholesky factor (fdyn)
};

// Full inverse dynamics: tau = M qdd + C qd + g + F(qd).
VectorJ rne(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd, JointIn qdd);
// Gravity load g(q) (the torque that holds the arm still).
VectorJ gravload(const RobotModel& model, Workspace& ws, JointIn q);
// Coriolis and centripetal torques C(q, qd) qd (no gravity, no friction).
VectorJ coriolis(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd);
// C(q, qd) qd + g(q) in one pass (what computed-torque and sliding-mode controllers need next to M).
VectorJ nonlinear(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd);
// Drive friction F(qd) on the link side: G^2 B qd + |G| Tc(sign qd) (zero at qd = 0).
VectorJ friction(const RobotModel& model, JointIn qd);
// Inertia matrix M(q), motor inertias included.
MatrixJ inertia(const RobotModel& model, Workspace& ws, JointIn q);
// Coriolis matrix C(q, qd) with C qd = coriolis(q, qd) and Mdot - 2C skew-symmetric (Christoffel symbols,
// from finite differences of M: for tests and analysis, not for the simulation loop).
MatrixJ coriolis_matrix(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd);

// The torque a model-based controller applies for the joint acceleration v: tau = M(q) v + C qd + g + F,
// which is rne(q, qd, v). With generated code (model.generated) it is computed as M v + h, and h and M's
// factors are left in `memo` (robot/factors_memo.hpp; null: kept nowhere): fdyn() of the same model at the
// same (q, qd) with that memo - the plant the controller drives, in the same solver stage - then only solves
// with them, for the same qdd to the bit. The two ways of computing tau agree to rounding; the generic
// kernels take rne(), the cheaper there, and leave the memo alone.
VectorJ controller_torque(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd, JointIn v,
                          FactorsMemo* memo);

// Forward dynamics qdd = M^-1 (tau - C qd - g - F). Returns false, leaving qdd unspecified, when M(q) is not
// positive definite (a model without inertia about some joint axis). With generated code and a memo that
// holds this model's factors at this (q, qd) to the bit (controller_torque), it solves with those: the same
// qdd, whichever call came first; the memo counts the reuses and misses. Null: no reuse.
bool fdyn(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd, JointIn tau, VectorJ& qdd,
          FactorsMemo* memo = nullptr);

// Kinetic energy 0.5 qd' M qd and potential energy -sum m_i g . p_ci (zero at the base), for energy checks.
double kinetic_energy(const RobotModel& model, Workspace& ws, JointIn q, JointIn qd);
double potential_energy(const RobotModel& model, JointIn q);

}  // namespace blocksim::robot
