// A joint-space trajectory from q0 to qf over a given time, as the Robotics Toolbox's jtraj: each joint
// follows the quintic with zero acceleration at both ends, so position, velocity and acceleration are
// continuous and a model-based controller gets a feed-forward without jumps.
#include "blocks/framework/registry.hpp"

#include "blocks/math/broadcast.hpp"
#include "blocks/sources/quintic.hpp"

namespace blocksim {

namespace {

class Jtraj final : public Block {
 public:
  explicit Jtraj(const Params& p) : t0_(p.real("t_start")), duration_(p.real("duration")) {
    if (!(duration_ > 0)) p.fail("duration", "must be > 0 s");
    const int w = broadcast_common(p, {{"q0", &q0_}, {"qf", &qf_}, {"qd0", &v0_}, {"qdf", &vf_}});
    // Slopes per unit of the motion's time fraction (the quintic's s), as quintic() takes them.
    v0_ *= duration_;
    vf_ *= duration_;
    add_output("q", w, {"joint positions (rad or m)", "n (joints)"});
    add_output("qd", w, {"joint velocities", "n (joints)"});
    add_output("qdd", w, {"joint accelerations", "n (joints)"});
  }

  void outputs(const BlockIo& io) const override {
    auto q = io.out(0), qd = io.out(1), qdd = io.out(2);
    const double s = (io.t - t0_) / duration_;
    for (size_t j = 0; j < q.size(); ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      if (!(s > 0) || s >= 1) {  // at rest before the start and after the end
        q[j] = s >= 1 ? qf_(i) : q0_(i);
        qd[j] = qdd[j] = 0;
        continue;
      }
      const QuinticPoint pt = quintic(s, q0_(i), v0_(i), qf_(i), vf_(i));
      q[j] = pt.p;
      qd[j] = pt.dp / duration_;
      qdd[j] = pt.ddp / (duration_ * duration_);
    }
  }

  void breakpoints(double t_end, std::vector<double>& times) const override {
    add_breakpoints(Eigen::Vector2d(t0_, t0_ + duration_), t_end, times);
  }

 private:
  Eigen::VectorXd q0_, qf_, v0_, vf_;
  double t0_, duration_;
};

}  // namespace

BlockInfo jtraj_info() {
  return {
      .type = "jtraj",
      .doc = R"(Joint-space trajectory from q0 to qf, as the Robotics Toolbox's jtraj: over [t_start,
          t_start + duration] each joint follows the quintic polynomial with the given end velocities (zero
          by default) and zero end accelerations; before it the output rests at q0, after it at qf. Outputs
          position, velocity and acceleration, for a controller's ref, ref_d and ref_dd. The start and end
          are solver breakpoints. With nonzero qd0 or qdf the velocity jumps at the ends (to chain motions,
          start the next one where this one ends).)",
      .params = {required_param("q0", ParamType::Vector, "start positions (one per joint, or one for all)"),
                 required_param("qf", ParamType::Vector, "goal positions (one per joint, or one for all)"),
                 required_param("duration", ParamType::Real, "time of the motion in s, > 0"),
                 param("t_start", ParamType::Real, "0", "time the motion starts, s").at_least(0),
                 param("qd0", ParamType::Vector, "0",
                       "velocity at the start (one per joint, or one for all)"),
                 param("qdf", ParamType::Vector, "0", "velocity at the end (one per joint, or one for all)")},
      .sample_time = SampleTime::Continuous,
      .example = "{q0: [0, 0], qf: [1, -0.5], duration: 2}",
      .make = factory<Jtraj>};
}

}  // namespace blocksim
