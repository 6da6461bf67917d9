// SISO transfer function num(s)/den(s), realised in controllable canonical form (canonical_form.hpp).
#include "blocks/framework/registry.hpp"

#include "blocks/continuous/canonical_form.hpp"

namespace blocksim {

namespace {

class TransferFcn final : public CanonicalContinuous {
 public:
  explicit TransferFcn(const Params& p)
      : CanonicalContinuous(realise_descending(p, p.vector("num"), p.vector("den"), "num", "den"),
                            "transfer_fcn") {}
};

}  // namespace

BlockInfo transfer_fcn_info() {
  return {.type = "transfer_fcn",
          .doc = R"(SISO transfer function Y(s)/U(s) = num(s)/den(s), Simulink's Transfer Fcn,
              coefficients in descending powers of s (num: [1], den: [1, 2] is 1/(s + 2)). Must be
              proper. Realised in controllable canonical form (as MATLAB's tf2ss), zero initial state;
              direct feedthrough only when num and den have the same degree.)",
          .params = {param("num", ParamType::Vector, "1", "numerator coefficients, descending powers of s"),
                     param("den", ParamType::Vector, "[1, 1]",
                           "denominator coefficients, descending powers of s, the first not 0 "
                           "(degree >= that of num)")},
          .sample_time = SampleTime::Continuous,
          .example = "{num: 1, den: [1, 2, 1]}",
          .make = factory<TransferFcn>};
}

}  // namespace blocksim
