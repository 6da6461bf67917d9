// SISO discrete filter num(z^-1)/den(z^-1), ascending powers of z^-1 (DSP convention), realised as
// discrete_transfer_fcn once written in descending powers of z.
#include "blocks/framework/registry.hpp"

#include <algorithm>

#include "blocks/continuous/canonical_form.hpp"

namespace blocksim {

namespace {

// Zeros at the end (of the highest powers of z^-1) do not change the polynomial in z^-1.
Eigen::VectorXd strip_trailing_zeros(const Eigen::VectorXd& v) {
  Eigen::Index n = v.size();
  while (n > 0 && v(n - 1) == 0) --n;
  return v.head(n);
}

// b0 + b1 z^-1 + … + bm z^-m over a0 + … + an z^-n, times z^N/z^N with N = max(m, n): the coefficients
// become those of descending powers of z, each list padded with zeros at its end to N + 1.
CanonicalForm filter_form(const Params& p) {
  const Eigen::VectorXd num = strip_trailing_zeros(p.vector("num"));
  const Eigen::VectorXd den = strip_trailing_zeros(p.vector("den"));
  if (den.size() == 0) p.fail("den", "must not be zero");
  if (den(0) == 0) {
    p.fail("den",
           "must start with a nonzero coefficient (of z^0): with a0 = 0 the filter would need "
           "future inputs; divide through so that den starts with 1");
  }
  const Eigen::Index n = std::max(num.size(), den.size());
  Eigen::VectorXd num_z = Eigen::VectorXd::Zero(n), den_z = Eigen::VectorXd::Zero(n);
  num_z.head(num.size()) = num;
  den_z.head(den.size()) = den;
  return realise_descending(p, num_z, den_z, "num", "den");
}

class DiscreteFilter final : public CanonicalDiscrete {
 public:
  explicit DiscreteFilter(const Params& p) : CanonicalDiscrete(filter_form(p), "discrete_filter") {}
};

}  // namespace

BlockInfo discrete_filter_info() {
  return {.type = "discrete_filter",
          .doc = R"(SISO discrete filter, Simulink's Discrete Filter: Y/U = (b0 + b1 z^-1 + … + bm z^-m) /
              (a0 + a1 z^-1 + … + an z^-n), coefficients in ascending powers of z^-1 (num: [b0, b1, …],
              den: [a0, a1, …]), so a0 y[k] = b0 u[k] + … + bm u[k-m] - a1 y[k-1] - … - an y[k-n]
              (scipy.signal.lfilter's convention). a0 must not be 0. Realised as discrete_transfer_fcn
              after multiplying through by z^max(m, n), zero initial state. Needs a block-level
              sample_time; direct feedthrough only when b0 is not 0.)",
          .params = {param("num", ParamType::Vector, "1", "numerator b0, b1, …: ascending powers of z^-1"),
                     param("den", ParamType::Vector, "[1, -0.5]",
                           "denominator a0, a1, …: ascending powers of z^-1 (a0 not 0)")},
          .sample_time = SampleTime::Discrete,
          .example = "{num: [0.5, 0.5], den: [1, -0.2]}",
          .make = factory<DiscreteFilter>};
}

}  // namespace blocksim
