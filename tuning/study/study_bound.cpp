// The study's bound phase: the MSE's yardsticks per link, the best open-loop run's and a certified lower
// bound (physical_limit.hpp).
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "analysis/step_metrics.hpp"
#include "robot/loader.hpp"
#include "robot/model.hpp"
#include "tuning/physical_limit.hpp"
#include "tuning/study/phases.hpp"

namespace blocksim::tuning {

namespace {

robot::VectorJ vector_of(const std::vector<double>& v) {
  robot::VectorJ out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t k = 0; k < v.size(); ++k) out[static_cast<Eigen::Index>(k)] = v[k];
  return out;
}

// The drives' limits come from the robot file, as the plant applies them.
robot::VectorJ drive_limits(const robot::RobotModel& model, const StudyLowerBound& b) {
  robot::VectorJ tau_max(model.n);
  for (int j = 0; j < model.n; ++j) {
    tau_max(j) = model.links[static_cast<std::size_t>(j)].tau_max;
    if (!std::isfinite(tau_max(j)))
      throw InputError(b.loc, "lower_bound: robot file '" + b.model + "' gives joint " +
                                  std::to_string(j + 1) + " no tau_max: an unlimited drive has no least MSE");
  }
  return tau_max;
}

// Where the runs went on link i: the true angles every controller's and yardstick's run logged.
void record_runs(StudyState& s, int i, LinkBound& lb) {
  lb.run_q_min = 1e300, lb.run_q_max = -1e300;
  const StudySignal& pos = s.spec.position;
  for (const auto* group : {&s.controllers, &s.yardsticks}) {
    for (const auto* e : *group) {
      const auto& t = s.tables.get(s.run_file(*e, expand(pos.file, i)));
      const auto col = t.column(column_of(t, expand(pos.column, i), pos.loc));
      const auto time = t.column(0);
      for (std::size_t r = 0; r < col.size(); ++r) {
        lb.run_q_min = std::min(lb.run_q_min, col[r]);
        lb.run_q_max = std::max(lb.run_q_max, col[r]);
        if (r > 0 && time[r] > time[r - 1])
          lb.run_rate_max =
              std::max(lb.run_rate_max, std::abs(col[r] - col[r - 1]) / (time[r] - time[r - 1]));
      }
    }
  }
}

void bound_links(StudyState& s, const StudyLowerBound& b) {
  robot::RobotModel model = robot::load_robot(b.model);
  if (b.joints > 0 && b.joints < model.n)
    model = robot::reduced(model, b.joints, robot::VectorJ::Zero(model.n - b.joints));
  MotionBox box;
  box.q_lo = vector_of(b.q_lo), box.q_hi = vector_of(b.q_hi), box.qd_max = vector_of(b.qd_max);
  box.grid = b.grid;
  const robot::VectorJ tau_max = drive_limits(model, b);
  if (!s.args.quiet) s.err << "== lower bound on the MSE (" << b.model << ")\n";
  for (int i = 1; i <= s.spec.links; ++i) {
    const double amax = max_joint_acceleration(model, i - 1, box, tau_max);
    const DoubleIntegratorBound db = double_integrator_mse_bound(b.step, amax, b.t_end, b.dt);
    LinkBound lb;
    lb.lower = db.lower, lb.primal = db.primal, lb.a_max = amax;
    const auto k = static_cast<Eigen::Index>(i - 1);
    lb.box_q_lo = box.q_lo(k), lb.box_q_hi = box.q_hi(k), lb.box_qd_max = box.qd_max(k);
    record_runs(s, i, lb);
    s.res().lower_bounds.push_back(lb);
  }
}

}  // namespace

void bound_open_loop(StudyState& s) {
  const StudySignal& pos = s.spec.position;
  for (const auto* y : s.yardsticks) {
    if (y->role != "open_loop") continue;
    s.res().has_open_loop = true;
    s.res().open_loop_name = y->name;
    s.open_loop.emplace();
    for (int i = 1; i <= s.spec.links; ++i) {
      const auto& t = s.tables.get(s.run_file(*y, expand(pos.file, i)));
      const auto yc = column_of(t, expand(pos.column, i), pos.loc);
      const auto rc = column_of(t, expand(pos.reference, i), pos.loc);
      s.open_loop->push_back(analysis::mean_square_error(t.column(yc), t.column(rc)));
    }
  }
}

void bound_lower(StudyState& s) {
  if (!s.spec.lower_bound) return;
  const StudyLowerBound& b = *s.spec.lower_bound;
  s.res().has_lower_bound = true;
  try {
    bound_links(s, b);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& ex) {
    throw InputError(b.loc, std::string("lower_bound: ") + ex.what());
  }
}

}  // namespace blocksim::tuning
