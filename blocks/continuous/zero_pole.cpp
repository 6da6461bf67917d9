// SISO zero-pole-gain model k (s - z1)…(s - zm) / ((s - p1)…(s - pn)), realised as transfer_fcn is.
#include "blocks/framework/registry.hpp"

#include "blocks/continuous/canonical_form.hpp"

namespace blocksim {

namespace {

class ZeroPole final : public CanonicalContinuous {
 public:
  explicit ZeroPole(const Params& p) : CanonicalContinuous(zero_pole_form(p), "zero_pole") {}
};

}  // namespace

BlockInfo zero_pole_info() {
  return {
      .type = "zero_pole",
      .doc = R"(SISO zero-pole-gain model, Simulink's Zero-Pole: Y(s)/U(s) = gain (s - z1)…(s - zm) /
              ((s - p1)…(s - pn)), m <= n. Zeros and poles are a list of real roots ([-1, -2]) or a list
              of [re, im] rows, each row the conjugate pair re ± j im (a real root when im = 0):
              [[-1, 0], [-0.5, 0.866]] is -1, -0.5 + 0.866j and -0.5 - 0.866j, so the model is always
              real. Realised as transfer_fcn is (controllable canonical form of the expanded polynomials),
              zero initial state; direct feedthrough only when m = n.)",
      .params = {param("zeros", ParamType::Matrix, "", std::string("zeros: ") + kRootsDoc + "; absent: none"),
                 required_param("poles", ParamType::Matrix, std::string("poles: ") + kRootsDoc),
                 param("gain", ParamType::Real, "1", "gain k")},
      .sample_time = SampleTime::Continuous,
      .example = "{zeros: [-3], poles: [[-1, 0], [-0.5, 0.866]], gain: 2}",
      .make = factory<ZeroPole>};
}

}  // namespace blocksim
