#include "robot/variant.hpp"

#include "util/number_format.hpp"

namespace blocksim::robot {

std::string ModelVariant::key() const {
  std::string k = "n=" + std::to_string(n) + "|locked=";
  for (Eigen::Index i = 0; i < locked.size(); ++i) k += format_number(locked(i)) + ",";
  k += "|payload=" + format_number(payload) + "|mass_scale=" + format_number(mass_scale) +
       "|friction_scale=" + format_number(friction_scale) + "|rigid=" + (rigid ? "1" : "0");
  return k;
}

RobotModel make_variant(const RobotModel& full, const ModelVariant& v) {
  const int n = v.n > 0 ? v.n : full.n;
  RobotModel m = n < full.n ? reduced(full, n, v.locked) : full;
  if (v.mass_scale != 1) {
    // Mass and inertia tensor scale together, the centre of mass stays: the same links made of a denser (or
    // lighter) material. Scaling after reduced() is the same as before it: lumping is linear in both.
    for (int i = 0; i < m.n; ++i) {
      auto& link = m.links[static_cast<size_t>(i)];
      link.mass *= v.mass_scale;
      link.inertia *= v.mass_scale;
    }
    finalize(m);
  }
  if (v.payload > 0) m = with_payload(m, v.payload);  // after scaling: the payload is the mass believed
  if (v.friction_scale != 1) {
    for (int i = 0; i < m.n; ++i) {
      auto& link = m.links[static_cast<size_t>(i)];
      link.B *= v.friction_scale, link.tc_pos *= v.friction_scale, link.tc_neg *= v.friction_scale;
    }
    finalize(m);
  }
  if (v.rigid) m = rigid_only(m);
  return m;
}

}  // namespace blocksim::robot
