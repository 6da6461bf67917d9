#include "blocks/continuous/canonical_form.hpp"

#include <algorithm>
#include <string>

namespace blocksim {

namespace {

// Leading zero coefficients (of the highest powers) do not change the polynomial.
Eigen::VectorXd strip_leading_zeros(const Eigen::VectorXd& v) {
  Eigen::Index first = 0;
  while (first < v.size() && v(first) == 0) ++first;
  return v.tail(v.size() - first);
}

// p(x) (x - r), coefficients in descending powers.
Eigen::VectorXd times_linear(const Eigen::VectorXd& p, double r) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(p.size() + 1);
  out.head(p.size()) = p;
  out.tail(p.size()) -= r * p;
  return out;
}

}  // namespace

double CanonicalForm::output(std::span<const double> x, std::span<const double> u) const {
  double y = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())).dot(c);
  if (d != 0) y += d * u[0];
  return y;
}

void CanonicalForm::next(std::span<const double> x, double u, std::span<double> next) const {
  if (next.empty()) return;
  // The top row first, from the old x; then the shift from the end, so that next may be x itself.
  const double top =
      u - Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size())).dot(a);
  for (size_t i = next.size() - 1; i > 0; --i) next[i] = x[i - 1];
  next[0] = top;
}

CanonicalForm controllable_form(const Eigen::VectorXd& num, const Eigen::VectorXd& den) {
  const Eigen::Index n = den.size() - 1;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  b.tail(num.size()) = num / den(0);
  CanonicalForm f;
  f.a = den.tail(n) / den(0);
  f.d = b(0);
  f.c = b.tail(n) - f.a * b(0);
  return f;
}

CanonicalForm realise_descending(const Params& p, const Eigen::VectorXd& num_given,
                                 const Eigen::VectorXd& den_given, const std::string& num_name,
                                 const std::string& den_name) {
  const Eigen::VectorXd num = strip_leading_zeros(num_given);
  const Eigen::VectorXd den = strip_leading_zeros(den_given);
  if (den.size() == 0) p.fail(den_name, "must not be zero");
  if (den.size() < den_given.size()) {
    p.fail(den_name,
           "has a zero leading coefficient (of the highest power): start it at the highest power "
           "whose coefficient is not zero");
  }
  if (num.size() > den.size()) {
    p.fail(num_name, "has degree " + std::to_string(num.size() - 1) + ", above the degree " +
                         std::to_string(den.size() - 1) + " of " + den_name +
                         " (the transfer function must be proper: lower the degree of " + num_name +
                         " or raise that of " + den_name + ")");
  }
  return controllable_form(num, den);
}

const char* const kRootsDoc =
    "a list of real roots, or a list of [re, im] rows, each re ± j im (a real root re when im = 0)";

Eigen::VectorXd poly_from_roots(const Params& p, const std::string& name) {
  Eigen::VectorXd poly = Eigen::VectorXd::Ones(1);
  if (!p.has(name)) return poly;
  const Value& v = p.value(name);
  if (!v.is_matrix) {
    const Eigen::VectorXd roots = p.vector(name);
    for (double r : roots) poly = times_linear(poly, r);
    return poly;
  }
  const Eigen::MatrixXd rows = p.matrix(name);
  if (rows.cols() != 2) {
    p.fail(name, "written as a list of lists needs rows [re, im] (2 numbers each), got rows of " +
                     std::to_string(rows.cols()));
  }
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    const double re = rows(i, 0), im = rows(i, 1);
    if (im == 0) {
      poly = times_linear(poly, re);
      continue;
    }
    // (x - re - j im)(x - re + j im) = x^2 - 2 re x + re^2 + im^2
    Eigen::VectorXd out = Eigen::VectorXd::Zero(poly.size() + 2);
    out.head(poly.size()) += poly;
    out.segment(1, poly.size()) -= 2 * re * poly;
    out.tail(poly.size()) += (re * re + im * im) * poly;
    poly = out;
  }
  return poly;
}

CanonicalForm zero_pole_form(const Params& p) {
  const Eigen::VectorXd zeros = poly_from_roots(p, "zeros");
  const Eigen::VectorXd poles = poly_from_roots(p, "poles");
  if (zeros.size() > poles.size()) {
    p.fail("zeros", "has " + std::to_string(zeros.size() - 1) + " zeros but poles has only " +
                        std::to_string(poles.size() - 1) +
                        " (the model must be proper: add poles or remove zeros)");
  }
  return realise_descending(p, p.real("gain") * zeros, poles, "zeros", "poles");
}

void require_siso(const Params& p, int input_width, const std::string& type) {
  if (input_width != 1) {
    p.fail_block(p.block_prefix() + type + " is SISO but input u has width " + std::to_string(input_width));
  }
}

CanonicalContinuous::CanonicalContinuous(CanonicalForm form, std::string type)
    : f_(std::move(form)), type_(std::move(type)) {
  add_input("u", 1, {"input (feedthrough only if deg num = deg den)"}, /*feedthrough=*/f_.feedthrough());
  add_output("y", 1, {"output"});
  set_states(f_.states(), 0);
}

void CanonicalContinuous::finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) {
  require_siso(p, in[0], type_);
}

void CanonicalContinuous::outputs(const BlockIo& io) const {
  io.out(0)[0] = f_.output(io.x(), io.in(0));
}

void CanonicalContinuous::derivatives(const BlockIo& io) const {
  f_.next(io.x(), io.in(0)[0], io.xdot());
}

void CanonicalContinuous::partials(const BlockIo& /*io*/, Partials& d) const {
  const auto n = f_.a.size();
  d.dy_dx(0).row(0) = f_.c.transpose();
  d.dy_du(0, 0)(0, 0) = f_.d;
  if (n == 0) return;
  auto a = d.dxdot_dx();
  a.row(0) = -f_.a.transpose();
  for (Eigen::Index i = 1; i < n; ++i) a(i, i - 1) = 1;
  d.dxdot_du(0)(0, 0) = 1;
}

CanonicalDiscrete::CanonicalDiscrete(CanonicalForm form, std::string type)
    : f_(std::move(form)), type_(std::move(type)) {
  add_input("u", 1, {"input (feedthrough only if deg num = deg den)"}, /*feedthrough=*/f_.feedthrough());
  add_output("y", 1, {"output"});
}

void CanonicalDiscrete::finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) {
  require_siso(p, in[0], type_);
  set_states(0, f_.states());
}

void CanonicalDiscrete::outputs(const BlockIo& io) const {
  io.out(0)[0] = f_.output(io.z(), io.in(0));
}

void CanonicalDiscrete::update(const BlockIo& io) const {
  const auto z = io.z();
  f_.next(z, io.in(0)[0], z);
}

}  // namespace blocksim
