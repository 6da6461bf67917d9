#include "design/trim.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::design {

namespace {

SourceLoc command_line() { return {"<command line>", 0, 0}; }

// Three digits: the message says how large, not the last bits a build's rounding decides.
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// "block.x", "block.x[2]", "block.z[0]", or a block's name: which of the states it selects.
bool select_states(const std::string& text, const std::vector<std::string>& names, std::vector<char>& free) {
  bool any = false;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    const std::string block = n.substr(0, n.rfind('.'));
    const std::string kind = n.substr(0, n.find('[', block.size()));
    if (n == text || kind == text || block == text) free[i] = 1, any = true;
  }
  return any;
}

}  // namespace

TrimResult trim(std::shared_ptr<const Diagram> d, const TrimOptions& o) {
  // Which --free name signals: the ones that select no state.
  LinearizeOptions lo;
  lo.trim = true, lo.at = o.at, lo.step = o.step;
  std::vector<double> target;
  for (const std::string& f : o.fix) {
    const size_t eq = f.find('=');
    if (eq == std::string::npos || eq + 1 == f.size())
      throw InputError(command_line(), "--fix '" + f + "' must be block.port=VALUE (VALUE,VALUE… for a wide signal)");
    lo.out.push_back(f.substr(0, eq));
    std::string rest = f.substr(eq + 1);
    std::vector<double> v;
    for (size_t start = 0; start <= rest.size();) {
      const size_t comma = std::min(rest.find(',', start), rest.size());
      try {
        size_t used = 0;
        const std::string item = rest.substr(start, comma - start);
        v.push_back(std::stod(item, &used));
        if (used != item.size()) throw std::invalid_argument(item);
      } catch (const std::exception&) {
        throw InputError(command_line(), "--fix '" + f + "': '" + rest + "' is not a number or a list of numbers");
      }
      start = comma + 1;
    }
    const SignalPoint p = parse_point(*d, lo.out.back(), "--fix");
    const size_t width = elements(*d, p).size();
    if (v.size() != width)
      throw InputError(command_line(), "--fix '" + f + "': " + std::to_string(v.size()) + " values for " + std::to_string(width) +
                                           " elements");
    target.insert(target.end(), v.begin(), v.end());
  }
  // A first function without signals gives the state names; --free names that select none are signals.
  std::vector<std::string> state_frees;
  {
    LinearizeOptions probe = lo;
    probe.out.clear();
    DiagramFunction f0(d, probe, d->solver());
    std::vector<char> dummy(static_cast<size_t>(f0.nx()), 0);
    for (const std::string& fr : o.free) {
      if (select_states(fr, f0.state_names(), dummy)) state_frees.push_back(fr);
      else lo.in.push_back(fr);
    }
  }
  DiagramFunction f(d, lo, d->solver());
  if (f.hybrid())
    throw InputError({"<command line>", 0, 0}, "trim of a sampled loop (continuous and sampled states) is not supported: "
                                               "take the operating point of a simulation with --at T");
  const long nx = f.nx(), nu = f.nu(), ny = f.ny();
  std::vector<char> free_x(static_cast<size_t>(nx), state_frees.empty() ? 1 : 0);
  for (const std::string& s : state_frees) select_states(s, f.state_names(), free_x);
  std::vector<long> xi;
  for (long i = 0; i < nx; ++i) {
    if (free_x[static_cast<size_t>(i)]) xi.push_back(i);
  }
  const auto nfx = static_cast<long>(xi.size());
  const bool sampled = f.sample_time() > 0;
  Eigen::VectorXd x = f.x0(), u = Eigen::VectorXd::Zero(nu), fx, y;
  const Eigen::Map<const Eigen::VectorXd> goal(target.data(), ny);
  std::vector<std::string> names;
  for (const auto& n : f.state_names()) names.push_back((sampled ? "x[k+1] - x[k] of " : "derivative of ") + n);
  for (const auto& n : f.y_names()) names.push_back("output " + n + " minus its --fix value");
  const auto residual = [&](const Eigen::VectorXd& xs, const Eigen::VectorXd& us) {
    f.eval(xs, us, fx, y);
    Eigen::VectorXd r(nx + ny);
    r.head(nx) = sampled ? Eigen::VectorXd(fx - xs) : fx;
    r.tail(ny) = y - goal;
    return r;
  };
  const auto scaled_max = [&](const Eigen::VectorXd& r, long& where) {
    double worst = -1;
    for (long i = 0; i < r.size(); ++i) {
      const double scale = i < nx ? 1 + std::abs(x[i]) : 1 + std::abs(goal[i - nx]);
      const double v = std::abs(r[i]) / scale;
      if (!(v <= worst)) worst = v, where = i;  // NaN wins
    }
    return worst;
  };
  TrimResult res;
  Eigen::VectorXd r = residual(x, u);
  long where = 0;
  double worst = scaled_max(r, where);
  for (int it = 0; it < o.max_iterations && !(worst <= o.tol); ++it) {
    const LinearModel m = f.linearize(x, u, false);
    res.method = m.method;
    Eigen::MatrixXd J(nx + ny, nfx + nu);
    for (long j = 0; j < nfx; ++j) {
      J.col(j).head(nx) = m.A.col(xi[static_cast<size_t>(j)]);
      if (sampled) J(xi[static_cast<size_t>(j)], j) -= 1;
      J.col(j).tail(ny) = m.C.col(xi[static_cast<size_t>(j)]);
    }
    J.block(0, nfx, nx, nu) = m.B;
    J.block(nx, nfx, ny, nu) = m.D;
    const Eigen::VectorXd dz = J.completeOrthogonalDecomposition().solve(-r);
    // Backtracking: halve the step until the residual falls.
    double lambda = 1;
    const double before = r.norm();
    Eigen::VectorXd xn = x, un = u, rn;
    for (int k = 0; k < 30; ++k, lambda /= 2) {
      xn = x, un = u;
      for (long j = 0; j < nfx; ++j) xn[xi[static_cast<size_t>(j)]] += lambda * dz[j];
      un += lambda * dz.tail(nu);
      rn = residual(xn, un);
      if (rn.norm() < before) break;
    }
    x = xn, u = un, r = rn;
    worst = scaled_max(r, where);
    res.iterations = it + 1;
  }
  res.residual = worst;
  if (!(worst <= o.tol)) {
    throw std::runtime_error("trim did not converge in " + std::to_string(res.iterations) + " iterations: the largest residual is the " +
                             names[static_cast<size_t>(where)] + ", " + short_number(r[where]) +
                             " (free more states or signals with --free, fix fewer outputs, or start elsewhere with --at)");
  }
  residual(x, u);  // the diagram at the solution, for the held signals' values
  res.op.t = f.t();
  res.op.states = f.block_states(x);
  res.op.signals = f.held_signals(u);
  return res;
}

}  // namespace blocksim::design
