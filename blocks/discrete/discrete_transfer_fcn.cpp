// SISO discrete transfer function num(z)/den(z), descending powers of z, in controllable canonical form.
#include "blocks/framework/registry.hpp"

#include "blocks/continuous/canonical_form.hpp"

namespace blocksim {

namespace {

class DiscreteTransferFcn final : public CanonicalDiscrete {
 public:
  explicit DiscreteTransferFcn(const Params& p)
      : CanonicalDiscrete(realise_descending(p, p.vector("num"), p.vector("den"), "num", "den"),
                          "discrete_transfer_fcn") {}
};

}  // namespace

BlockInfo discrete_transfer_fcn_info() {
  return {.type = "discrete_transfer_fcn",
          .doc = R"(SISO discrete transfer function Y(z)/U(z) = num(z)/den(z), Simulink's Discrete Transfer
              Fcn: coefficients in descending powers of z (num: [1], den: [1, -0.5] is 1/(z - 0.5), so
              y[k] = 0.5 y[k-1] + u[k-1]). Must be proper (deg num <= deg den) and den's first coefficient
              must not be 0. Realised in the controllable canonical form transfer_fcn uses, with zero
              initial state: at each hit y[k] = C x[k] + D u[k], then x[k+1] = A x[k] + B u[k]. Needs a
              block-level sample_time; direct feedthrough only when num and den have the same degree.)",
          .params = {param("num", ParamType::Vector, "1", "numerator coefficients, descending powers of z"),
                     param("den", ParamType::Vector, "[1, -0.5]",
                           "denominator coefficients, descending powers of z (degree >= that of num; the "
                           "first one not 0)")},
          .sample_time = SampleTime::Discrete,
          .example = "{num: [1, -0.8], den: [1, -1]}",
          .make = factory<DiscreteTransferFcn>};
}

}  // namespace blocksim
