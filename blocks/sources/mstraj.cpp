// A multi-segment joint-space trajectory through via points, as the Robotics Toolbox's mstraj: straight
// segments at constant velocity, joined by blends of t_acc centred on each point (and on the start and the
// goal, where the arm is at rest). In a blend the velocity goes from the incoming segment's to the outgoing
// one's along the rest-to-rest quintic, so the acceleration is continuous too (mstraj's blends are
// polynomial as well); the path passes each via point within |dv| t_acc * 5/64, dv the change of velocity.
#include "blocks/framework/registry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "blocks/math/broadcast.hpp"
#include "blocks/sources/quintic.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

// The integral of the rest-to-rest quintic from 0 to s: the fraction of a blend's change of velocity that
// has turned into position.
double smoothstep_integral(double s) {
  return s * s * s * s * (2.5 + s * (s - 3));
}

class Mstraj final : public Block {
 public:
  explicit Mstraj(const Params& p) : t_acc_(p.real("t_acc")) {
    const Eigen::MatrixXd via = p.matrix("via");
    const auto n = via.cols(), m = via.rows();
    if (n == 0 || m == 0) p.fail("via", "needs at least one point");
    points_.resize(m + 1, n);
    points_.row(0) = broadcast(p, "q0", static_cast<int>(n), "the number of columns of via").transpose();
    points_.bottomRows(m) = via;
    if (!(t_acc_ > 0)) p.fail("t_acc", "must be > 0 s (the time of each blend)");

    const bool timed = p.has("durations"), limited = p.has("qd_max");
    if (timed == limited) p.fail_block(p.block_prefix() + "give either durations or qd_max (not both)");
    const Eigen::VectorXd durations =
        timed ? broadcast(p, "durations", static_cast<int>(m), "the number of segments (rows of via)")
              : limited_durations(p, n, m);
    for (Eigen::Index i = 0; i < m; ++i) {
      if (!(durations(i) >= t_acc_)) {
        p.fail(timed ? "durations" : "t_acc",
               "segment " + std::to_string(i + 1) + " lasts " + format_number(durations(i)) +
                   " s, less than t_acc = " + format_number(t_acc_) +
                   " s: the blends at its ends would overlap (lengthen it or shorten t_acc)");
      }
    }
    // Corner k is when the straight lines reach point k; its blend spans corner_k -+ t_acc / 2.
    corners_.resize(static_cast<size_t>(m + 1));
    corners_[0] = p.real("t_start") + t_acc_ / 2;
    for (Eigen::Index i = 0; i < m; ++i)
      corners_[static_cast<size_t>(i + 1)] = corners_[static_cast<size_t>(i)] + durations(i);
    // velocities_.row(k) is the velocity of the line into corner k (row 0: at rest before the start; row m+1:
    // at rest after the goal).
    velocities_ = Eigen::MatrixXd::Zero(m + 2, n);
    for (Eigen::Index i = 1; i <= m; ++i)
      velocities_.row(i) = (points_.row(i) - points_.row(i - 1)) / durations(i - 1);

    const int w = static_cast<int>(n);
    add_output("q", w, {"joint positions", "columns of via"});
    add_output("qd", w, {"joint velocities", "columns of via"});
    add_output("qdd", w, {"joint accelerations", "columns of via"});
  }

  void outputs(const BlockIo& io) const override {
    auto q = io.out(0), qd = io.out(1), qdd = io.out(2);
    const double half = t_acc_ / 2;
    // The last corner whose blend has begun by t.
    const auto after = std::upper_bound(corners_.begin(), corners_.end(), io.t,
                                        [&](double t, double corner) { return t < corner - half; });
    if (after == corners_.begin()) {  // at rest at the start
      for (size_t j = 0; j < q.size(); ++j)
        q[j] = points_(0, static_cast<Eigen::Index>(j)), qd[j] = qdd[j] = 0;
      return;
    }
    const auto k = static_cast<Eigen::Index>(after - corners_.begin()) - 1;
    const double corner = corners_[static_cast<size_t>(k)];
    const double dt = io.t - corner;
    if (dt < half) {  // in the blend at point k
      const double s = (dt + half) / t_acc_;
      const QuinticPoint h = smoothstep(s);
      const double H = smoothstep_integral(s);
      for (size_t j = 0; j < q.size(); ++j) {
        const auto c = static_cast<Eigen::Index>(j);
        const double v_in = velocities_(k, c), dv = velocities_(k + 1, c) - v_in;
        q[j] = points_(k, c) - v_in * half + t_acc_ * (v_in * s + dv * H);
        qd[j] = v_in + dv * h.p;
        qdd[j] = dv * h.dp / t_acc_;
      }
      return;
    }
    // On the line out of point k (at rest at the goal after its blend: that line's velocity is zero).
    for (size_t j = 0; j < q.size(); ++j) {
      const auto c = static_cast<Eigen::Index>(j);
      qd[j] = velocities_(k + 1, c);
      q[j] = points_(k, c) + qd[j] * dt;
      qdd[j] = 0;
    }
  }

  // Every blend's start and end: the acceleration's kinks.
  void breakpoints(double t_end, std::vector<double>& times) const override {
    const Eigen::Map<const Eigen::ArrayXd> corners(corners_.data(),
                                                   static_cast<Eigen::Index>(corners_.size()));
    add_breakpoints(corners - t_acc_ / 2, t_end, times);
    add_breakpoints(corners + t_acc_ / 2, t_end, times);
  }

 private:
  // Each segment as long as its slowest joint needs at qd_max (mstraj's qdmax), and no shorter than a blend.
  Eigen::VectorXd limited_durations(const Params& p, Eigen::Index n, Eigen::Index m) const {
    const Eigen::VectorXd qd_max =
        broadcast(p, "qd_max", static_cast<int>(n), "the number of columns of via");
    if (!(qd_max.array() > 0).all()) p.fail("qd_max", "must be > 0 for every joint");
    Eigen::VectorXd d(m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::ArrayXd dist = (points_.row(i + 1) - points_.row(i)).transpose().array().abs();
      d(i) = std::max((dist / qd_max.array()).maxCoeff(), t_acc_);
    }
    return d;
  }

  double t_acc_;
  Eigen::MatrixXd points_;      // row 0 the start, then the via points; the last is the goal
  Eigen::MatrixXd velocities_;  // row k: the velocity of the line into point k
  std::vector<double> corners_;
};

}  // namespace

BlockInfo mstraj_info() {
  return {
      .type = "mstraj",
      .doc = R"(Multi-segment joint-space trajectory through via points, as the Robotics Toolbox's mstraj:
          from q0 (at rest) through each row of via to the last row (at rest), on straight segments at
          constant velocity joined by blends of t_acc centred on every point. A blend's velocity moves
          from one segment's to the next along the rest-to-rest quintic, so position, velocity and
          acceleration are continuous; the path passes a via point within |dv| t_acc 5/64 (dv the change
          of velocity there) and reaches the goal exactly. Segment times are given (durations) or the least
          that keeps every joint within qd_max (and at least t_acc). The motion starts at t_start and lasts
          the sum of the segment times plus t_acc. Every blend's ends are solver breakpoints.)",
      .params = {required_param("via", ParamType::Matrix,
                                "via points, one row each (one column per joint); the last is the goal"),
                 required_param("q0", ParamType::Vector, "start positions (one per joint, or one for all)"),
                 required_param("t_acc", ParamType::Real, "time of each blend, s, > 0"),
                 param("durations", ParamType::Vector, "",
                       "time of each segment, s (one per row of via, or one for all); or give qd_max"),
                 param("qd_max", ParamType::Vector, "",
                       "speed limit per joint (or one for all): segments as short as it allows")
                     .at_least(0),
                 param("t_start", ParamType::Real, "0", "time the motion starts, s").at_least(0)},
      .sample_time = SampleTime::Continuous,
      .example = "{q0: [0, 0], via: [[1, 0], [1, 1]], durations: 2, t_acc: 0.5}",
      .make = factory<Mstraj>};
}

}  // namespace blocksim
