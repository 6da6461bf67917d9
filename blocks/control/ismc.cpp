// Integral sliding-mode control (paper eq. 40, Figure 4): s = de + 2 Lambda e + Lambda^2 int e dt,
// tau = M^(q_d'' - 2 Lambda de - Lambda^2 e) + C^ qd + g^ - K sw(s).
#include "blocks/framework/registry.hpp"

#include "blocks/control/sliding_mode.hpp"

namespace blocksim {

BlockInfo ismc_info() {
  BlockInfo info{
      .type = "ismc",
      .doc = R"(Integral sliding-mode control (the paper's eq. 40 and Figure 4, cleaned up as in
          docs/CONTROLLERS.md): with e = q - q_d, de = qd - ref_d, the surface s = de + 2 Lambda e +
          Lambda^2 int e dt (the integral is a state, from 0 or, with start_on_surface, from the value that
          puts s(0) on the surface) and tau = M^(q) (ref_dd - 2 Lambda de - Lambda^2 e) + C^(q, qd) qd +
          g^(q) + F^(qd) - K sw(s) (eq. 41 with its sign typo fixed). Model parameters and sw as for smc.
          On the surface the error obeys e'' + 2 Lambda e' + Lambda^2 e = 0 (critically damped); a constant
          torque error d moves s to phi d/K but the integral absorbs it, so the steady error is zero. With
          tau_max the output is clamped per joint and, with anti_windup (the default), the integral of a
          saturated joint is held while its error would drive the torque further into the limit: the
          integral enters tau only through -K sw(s), so integrating e pushes tau towards -e; a joint at
          +tau_max holds while e < 0, one at -tau_max while e > 0 (clamping, conditional integration, the
          rule of pid; docs/CONTROLLERS.md says why not back-calculation).)",
      .params = sliding_mode_params(),
      .sample_time = SampleTime::ContinuousOrDiscrete,
      .example =
          "{model: puma560, joints: 3, lambda: 15, k: 10, phi: 0.05, start_on_surface: true, output_s: true}",
      .make = [](const Params& p) { return make_sliding_mode(p, Surface::Integral); },
  };
  info.params.push_back(
      param("start_on_surface", ParamType::Bool, "false",
            "start the integral at -(de + 2 Lambda e) / Lambda^2 at t = 0, so that s(0) = 0 (Utkin's "
            "integral sliding mode: no reaching phase; with an exact model a step response does not "
            "overshoot). false: the integral starts at 0, as eq. 40 reads"));
  info.params.push_back(
      param("anti_windup", ParamType::Bool, "true",
            "with tau_max: hold the integral of a joint whose torque is saturated while its error e "
            "would push it further into the limit (clamping anti-windup; no effect without tau_max). false: "
            "the integral always integrates e and may wind up"));
  return info;
}

}  // namespace blocksim
