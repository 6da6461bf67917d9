#pragma once
// Dynamics compiled for one robot: straight-line C++ that the code generator (codegen/) writes from a robot
// file at build time, for the functions the simulation loop calls. A RobotModel whose `generated` points
// at one of these is computed by it (robot/dynamics.cpp); any other model by the generic kernels, which
// stay the reference. Signatures as the generic functions', over raw arrays of the model's n joints;
// matrices are written column-major (the inertia n x n, the tool pose 4 x 4).
#include "robot/types.hpp"

namespace blocksim::robot {

struct RobotModel;

struct GeneratedDynamics {
  const char* name;  // "puma560, 6 joints": what the code was generated from
  int n;
  bool (*matches)(const RobotModel& m);  // may this code compute m? (geometry and zero terms as generated)
  void (*rne)(const RobotModel& m, const double* q, const double* qd, const double* qdd, double* tau);
  void (*gravload)(const RobotModel& m, const double* q, double* tau);
  void (*nonlinear)(const RobotModel& m, const double* q, const double* qd, double* h);
  void (*inertia)(const RobotModel& m, const double* q, double* M);
  bool (*fdyn)(const RobotModel& m, const double* q, const double* qd, const double* tau, double* qdd);
  void (*fkine)(const RobotModel& m, const double* q, double* T);  // world <- tool, column-major 4 x 4
  // fdyn in two halves, for a model-based controller and the plant it drives when both are this model.
  // controller_torque() writes the controller's tau = M(q) v + h (h = C qd + g + F) and, into `factors`
  // (kFactors doubles), what fdyn at the same (q, qd) needs besides tau: h and M's L D L^T factors; it
  // returns whether M is positive definite, as fdyn would. solve() is then that fdyn, the same qdd to the
  // bit (the caller keeps the factors between the two calls: robot/factors_memo.hpp).
  static constexpr int kFactors = kMaxJoints * (kMaxJoints + 3) / 2;
  bool (*controller_torque)(const RobotModel& m, const double* q, const double* qd, const double* v,
                            double* tau, double* factors);
  void (*solve)(const RobotModel& m, const double* factors, const double* tau, double* qdd);
};

}  // namespace blocksim::robot
