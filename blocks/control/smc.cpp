// Sliding-mode control (paper section 4.2): s = de + Lambda e, tau = M^(q_d'' - Lambda de) + C^ qd + g^ - K
// sw(s).
#include "blocks/framework/registry.hpp"

#include "blocks/control/sliding_mode.hpp"

namespace blocksim {

BlockInfo smc_info() {
  return {.type = "smc",
          .doc = R"(Sliding-mode control (the paper's section 4.2, equations cleaned up as in
              docs/CONTROLLERS.md): with e = q - q_d, de = qd - ref_d, the surface s = de + Lambda e (eq.
              29) and tau = M^(q) (ref_dd - Lambda de) + C^(q, qd) qd + g^(q) + F^(qd) - K sw(s) (eqs.
              36-37, 43-45 with their sign typos fixed). M^, C^, g^, F^ come from the controller's own
              robot model (model, joints, locked, payload, mass_scale, rigid), which may differ from the
              plant's. sw = sign (phi = 0: the paper's eq. 38, chatters) or sat(s/phi) (boundary layer).
              With an exact model ds/dt = -M^-1 K sw(s): a single joint reaches s = 0 by t = M |s(0)| / K;
              on the surface e decays as exp(-Lambda t). A constant torque error d leaves s = phi d/K
              inside the layer, i.e. a steady error phi d/(K Lambda) (ismc removes it).)",
          .params = sliding_mode_params(),
          .sample_time = SampleTime::ContinuousOrDiscrete,
          .example = "{model: puma560, joints: 3, lambda: 5, k: 50, phi: 0.05, output_s: true}",
          .make = [](const Params& p) { return make_sliding_mode(p, Surface::Proportional); }};
}

}  // namespace blocksim
