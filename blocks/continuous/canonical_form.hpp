#pragma once
// One realisation of a SISO rational function num/den, shared by every block that takes one: transfer_fcn
// and zero_pole (continuous, x' = A x + B u) and discrete_transfer_fcn, discrete_filter and
// discrete_zero_pole (x[k+1] = A x[k] + B u[k]). They differ only in how the user writes num and den; once
// both are polynomials in descending powers (of s or z) the state equations have the same matrices, so the
// check, the canonical form and the arithmetic live here once.
#include <Eigen/Dense>
#include <span>
#include <string>

#include "blocks/framework/block.hpp"
#include "blocks/framework/params.hpp"

namespace blocksim {

// den made monic: den = p^n + a1 p^(n-1) + … + an, num padded to b0 p^n + … + bn (p is s or z).
// Controllable canonical form (as MATLAB's tf2ss):
//   next x1 = -a1 x1 - … - an xn + u,   next x(i) = x(i-1) for i > 1,
//   y = (b1 - a1 b0) x1 + … + (bn - an b0) xn + b0 u,
// where "next" is x' for a continuous block and x[k+1] for a discrete one.
struct CanonicalForm {
  Eigen::VectorXd a;  // a1…an
  Eigen::VectorXd c;  // b_i - a_i b0
  double d = 0;       // b0: nonzero only when deg num == deg den

  int states() const { return static_cast<int>(a.size()); }
  bool feedthrough() const { return d != 0; }

  // y = c·x + d u; reads u only when there is direct feedthrough (otherwise u may not be computed yet).
  double output(std::span<const double> x, std::span<const double> u) const;
  // next = A x + B u in place of `next`, which may be x itself (a discrete update).
  void next(std::span<const double> x, double u, std::span<double> next) const;
};

// The realisation of num/den, both in descending powers and already checked: den(0) != 0 and
// num.size() <= den.size().
CanonicalForm controllable_form(const Eigen::VectorXd& num, const Eigen::VectorXd& den);

// num and den as written in the parameters `num_name` and `den_name` (descending powers), checked:
// den not all zeros, and deg num <= deg den (proper). Leading zeros of num never matter; those of den are
// refused, at the parameter, saying what to write instead (dropping them would silently lower the order the
// user wrote, as Simulink refuses them too).
CanonicalForm realise_descending(const Params& p, const Eigen::VectorXd& num, const Eigen::VectorXd& den,
                                 const std::string& num_name, const std::string& den_name);

// The real coefficients, in descending powers, of the monic polynomial whose roots parameter `name` holds:
// a plain list gives real roots ([-1, -2]); a list of [re, im] rows gives re + j im and its conjugate for
// each row with im != 0, and the real root re for a row with im = 0 ([[-1, 0], [-0.5, 0.866]] is -1 and
// -0.5 ± 0.866j). Absent: no roots, the polynomial 1.
Eigen::VectorXd poly_from_roots(const Params& p, const std::string& name);
// The schema text shared by zero_pole and discrete_zero_pole for their zeros and poles.
extern const char* const kRootsDoc;

// The form of gain·Π(p - z_i)/Π(p - p_i) from the parameters zeros, poles and gain (zero_pole and
// discrete_zero_pole), refused at zeros when there are more zeros than poles.
CanonicalForm zero_pole_form(const Params& p);

// finalize() of a SISO block: input u must have width 1.
void require_siso(const Params& p, int input_width, const std::string& type);

// A continuous block realising a CanonicalForm with zero initial state (transfer_fcn, zero_pole).
class CanonicalContinuous : public Block {
 public:
  CanonicalContinuous(CanonicalForm form, std::string type);
  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override;
  void outputs(const BlockIo& io) const override;
  void derivatives(const BlockIo& io) const override;
  // The realisation's matrices: y = c'x + d u; x1' = -a'x + u, x(i)' = x(i-1).
  bool provides_partials() const override { return true; }
  void partials(const BlockIo& io, Partials& d) const override;

 private:
  CanonicalForm f_;
  std::string type_;
};

// A discrete block realising a CanonicalForm, state x in z (initially zero): at each hit outputs() gives
// y[k] = C x[k] + D u[k], then update() steps to x[k+1] = A x[k] + B u[k].
class CanonicalDiscrete : public Block {
 public:
  CanonicalDiscrete(CanonicalForm form, std::string type);
  void finalize(std::span<int> in, std::span<const int> out, const Params& p) override;
  void outputs(const BlockIo& io) const override;
  void update(const BlockIo& io) const override;

 private:
  CanonicalForm f_;
  std::string type_;
};

}  // namespace blocksim
