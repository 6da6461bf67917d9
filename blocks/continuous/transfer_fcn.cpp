// SISO transfer function num(s)/den(s), realised in controllable canonical form.
#include "blocks/framework/registry.hpp"

#include <string>

namespace blocksim {

namespace {

// Leading zero coefficients (of the highest powers) do not change the polynomial.
Eigen::VectorXd strip_leading_zeros(const Eigen::VectorXd& v) {
  Eigen::Index first = 0;
  while (first < v.size() && v(first) == 0) ++first;
  return v.tail(v.size() - first);
}

// The realisation, with den made monic: den = s^n + a1 s^(n-1) + … + an, num padded to b0 s^n + … + bn.
// Controllable canonical form (as MATLAB's tf2ss):
//   x1' = -a1 x1 - … - an xn + u,   x(i)' = x(i-1) for i > 1,
//   y = (b1 - a1 b0) x1 + … + (bn - an b0) xn + b0 u.
struct Realisation {
  Eigen::VectorXd a;  // a1…an
  Eigen::VectorXd c;  // b_i - a_i b0
  double d = 0;       // b0: nonzero only when deg num == deg den
};

Realisation realise(const Params& p) {
  const Eigen::VectorXd num = strip_leading_zeros(p.vector("num"));
  const Eigen::VectorXd den = strip_leading_zeros(p.vector("den"));
  if (den.size() == 0) p.fail("den", "must not be zero");
  if (num.size() > den.size()) {
    p.fail("num", "has degree " + std::to_string(num.size() - 1) + ", above the degree " +
                      std::to_string(den.size() - 1) + " of den (the transfer function must be proper)");
  }
  const Eigen::Index n = den.size() - 1;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  b.tail(num.size()) = num / den(0);
  Realisation r;
  r.a = den.tail(n) / den(0);
  r.d = b(0);
  r.c = b.tail(n) - r.a * b(0);
  return r;
}

class TransferFcn final : public Block {
 public:
  explicit TransferFcn(const Params& p) : r_(realise(p)) {
    add_input("u", 1, {"input (feedthrough only if deg num = deg den)"}, /*feedthrough=*/r_.d != 0);
    add_output("y", 1, {"output"});
    set_states(static_cast<int>(r_.a.size()), 0);
  }

  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    if (in[0] != 1) {
      p.fail_block(p.block_prefix() + "transfer_fcn is SISO but input u has width " + std::to_string(in[0]));
    }
  }

  void outputs(const BlockIo& io) const override {
    double y = io.vx().dot(r_.c);
    if (r_.d != 0) y += r_.d * io.in(0)[0];  // reads u only when it has direct feedthrough
    io.out(0)[0] = y;
  }

  void derivatives(const BlockIo& io) const override {
    const auto x = io.x();
    auto xdot = io.xdot();
    if (xdot.empty()) return;
    // Shift first (from the end), then the top row, which needs the old x.
    const double top = io.in(0)[0] - io.vx().dot(r_.a);
    for (size_t i = xdot.size() - 1; i > 0; --i) xdot[i] = x[i - 1];
    xdot[0] = top;
  }

  // The realisation's matrices: y = c'x + d u; x1' = -a'x + u, x(i)' = x(i-1).
  bool provides_partials() const override { return true; }
  void partials(const BlockIo& /*io*/, Partials& d) const override {
    const auto n = r_.a.size();
    d.dy_dx(0).row(0) = r_.c.transpose();
    d.dy_du(0, 0)(0, 0) = r_.d;
    if (n == 0) return;
    auto a = d.dxdot_dx();
    a.row(0) = -r_.a.transpose();
    for (Eigen::Index i = 1; i < n; ++i) a(i, i - 1) = 1;
    d.dxdot_du(0)(0, 0) = 1;
  }

 private:
  Realisation r_;
};

}  // namespace

BlockInfo transfer_fcn_info() {
  return {.type = "transfer_fcn",
          .doc = R"(SISO transfer function Y(s)/U(s) = num(s)/den(s), coefficients in descending powers of
              s (num: [1], den: [1, 2] is 1/(s + 2)). Must be proper. Realised in controllable canonical
              form (as MATLAB's tf2ss), zero initial state; direct feedthrough only when num and den have
              the same degree.)",
          .params = {param("num", ParamType::Vector, "1", "numerator coefficients, descending powers of s"),
                     param("den", ParamType::Vector, "[1, 1]",
                           "denominator coefficients, descending powers of s (degree >= that of num)")},
          .sample_time = SampleTime::Continuous,
          .example = "{num: 1, den: [1, 2, 1]}",
          .make = factory<TransferFcn>};
}

}  // namespace blocksim
