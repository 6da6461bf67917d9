// SISO discrete zero-pole-gain model k (z - z1)…(z - zm) / ((z - p1)…(z - pn)), realised as
// discrete_transfer_fcn is.
#include "blocks/framework/registry.hpp"

#include <string>

#include "blocks/continuous/canonical_form.hpp"

namespace blocksim {

namespace {

class DiscreteZeroPole final : public CanonicalDiscrete {
 public:
  explicit DiscreteZeroPole(const Params& p) : CanonicalDiscrete(zero_pole_form(p), "discrete_zero_pole") {}
};

}  // namespace

BlockInfo discrete_zero_pole_info() {
  return {
      .type = "discrete_zero_pole",
      .doc = R"(SISO discrete zero-pole-gain model, Simulink's Discrete Zero-Pole: Y(z)/U(z) = gain
              (z - z1)…(z - zm) / ((z - p1)…(z - pn)), m <= n. Zeros and poles are written as for
              zero_pole: a list of real roots, or a list of [re, im] rows each standing for re ± j im (a
              real root when im = 0). Realised as discrete_transfer_fcn is, zero initial state. Needs a
              block-level sample_time; direct feedthrough only when m = n.)",
      .params = {param("zeros", ParamType::Matrix, "", std::string("zeros: ") + kRootsDoc + "; absent: none"),
                 required_param("poles", ParamType::Matrix, std::string("poles: ") + kRootsDoc),
                 param("gain", ParamType::Real, "1", "gain k")},
      .sample_time = SampleTime::Discrete,
      .example = "{zeros: [0.5], poles: [[0.9, 0], [0.6, 0.3]], gain: 0.1}",
      .make = factory<DiscreteZeroPole>};
}

}  // namespace blocksim
