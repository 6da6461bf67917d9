#pragma once
// The least MSE any controller could reach on a torque-limited arm: a true lower bound, per joint, for a step
// of the joint's reference from rest.
//
// Relaxation: each joint on its own as a double integrator q'' = u with |u| <= a_max, where a_max is the
// largest acceleration the joint's drive can give anywhere on the motion (max over a grid of the motion's box
// of q and q', of |q''_i| with every torque at its limit's worst sign: robot::fdyn). Every trajectory the arm
// can follow is one the relaxation allows (on the grid), so its least MSE lies below every achieved one.
//
// The sampled MSE over the log grid t_k = k dt (k = 0..N) of a continuous trajectory with |q''| <= a obeys
// |q_{k+1} - 2 q_k + q_{k-1}| <= a dt^2 and |q_1| <= a dt^2 / 2 (q_0 = 0, q'(0) = 0): a box-constrained least
// squares problem over the second differences, convex, solved by projected gradient. The bound is the value
// of its Fenchel dual at the residual of the iterate (any dual point bounds the primal from below), so the
// number returned is certified whatever the iteration count; the primal value beside it says how tight it is.
#include <string>

#include "robot/model.hpp"

namespace blocksim::tuning {

struct DoubleIntegratorBound {
  double lower = 0;   // certified: no sampled trajectory with |q''| <= a_max has a smaller MSE
  double primal = 0;  // the window's MSE of the best relaxed trajectory found (>= lower: the solver's gap)
  int iterations = 0;
};

// Least MSE over samples k = 0..N (N = round(t_end / dt)) of e_k = step - q_k, from q = q' = 0.
DoubleIntegratorBound double_integrator_mse_bound(double step, double a_max, double t_end, double dt);

// The motion's box: joint angles in [q_lo, q_hi] (one per joint of the model), rates |q'| <= qd_max.
struct MotionBox {
  robot::VectorJ q_lo, q_hi, qd_max;
  int grid = 5;  // points per joint and per rate on the grid (the box's corners are always in it)
};

// max |q''_joint| over the box's grid and every torque with |tau_j| <= tau_max_j: at each grid point that is
// |(M^-1 h)_joint| + sum_j |(M^-1)_joint,j| tau_max_j, h = C q' + g + F(q') the model's own. joint is
// 0-based.
double max_joint_acceleration(const robot::RobotModel& model, int joint, const MotionBox& box,
                              const robot::VectorJ& tau_max);

}  // namespace blocksim::tuning
