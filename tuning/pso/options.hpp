#pragma once
// How the swarm moves. Defaults are the paper's: inertia-weight PSO, 20 particles, 100 iterations,
// c1 = c2 = 2, w falling linearly from 0.9 to 0.4.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace blocksim::pso {

enum class Variant {
  inertia,       // v = w v + c1 r1 (p - x) + c2 r2 (l - x)          (Shi & Eberhart; the paper's)
  constriction,  // v = chi (v + c1 r1 (p - x) + c2 r2 (l - x))      (Clerc & Kennedy 2002, chi from c1 + c2)
  random,  // x = a fresh uniform sample of the box every iteration: pure random search, the baseline that
           // tells whether the swarm's moves are worth anything at the same budget
};

enum class Topology {
  global,  // l = the best position found by any particle (gbest)
  ring,    // l = the best of particle i-1, i, i+1 (indices modulo the swarm size): slower to collapse
};

// What happens when x + v leaves [lower, upper] in a dimension (in search space, so log(x) for log scale):
enum class BoundHandling {
  clamp,    // x is set to the bound it crossed and that velocity component to 0
  reflect,  // x is mirrored back inside at the bound it crossed and that velocity component reversed
};

struct Options {
  std::size_t particles = 20;
  std::size_t iterations = 100;  // each iteration evaluates every particle once
  Variant variant = Variant::inertia;
  Topology topology = Topology::global;
  // Inertia weight at the first and at the last iteration, linear in between; equal values give a constant w.
  // Not used by the constriction variant.
  double w_start = 0.9;
  double w_end = 0.4;
  double c1 = 2.0;  // cognitive (own best) acceleration
  double c2 = 2.0;  // social (neighbourhood best) acceleration
  // Maximum speed per dimension as a fraction of that dimension's (search-space) range; also the range of the
  // initial velocities, which are uniform in [-vmax, vmax].
  double vmax = 0.2;
  BoundHandling bounds = BoundHandling::clamp;
  // Stall criterion (off when stall_iterations == 0): stop once the best value has improved by no more than
  // stall_tolerance * |best| over the last stall_iterations iterations.
  std::size_t stall_iterations = 0;
  double stall_tolerance = 1e-6;
  // The value a failed evaluation (non-finite result or exception) gets. +inf ranks it below every success.
  double penalty = std::numeric_limits<double>::infinity();
  std::uint64_t seed = 1;

  // The recommended settings of a variant: inertia as above; constriction with c1 = c2 = 2.05 (chi = 0.7298).
  // vmax stays 0.2 (the tune spec example's): on the 10-D test functions at 20 x 100 a smaller vmax
  // (0.05-0.1) scores better, but those functions have their minimum near the middle of the box, which
  // rewards a swarm that barely explores; a real tuning problem is not that kind.
  static Options defaults(Variant v);
};

// Throws std::invalid_argument naming the first thing wrong.
void validate(const Options& o);

// Clerc & Kennedy's constriction coefficient chi = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|, phi = c1 + c2 > 4.
double constriction_factor(double phi);
// Inertia weight of move `move` (0-based): a run of N iterations moves the swarm N-1 times (after every
// evaluation but the last), the first move with w_start and the last with w_end.
double inertia_weight(const Options& o, std::size_t move);

std::string_view to_string(Variant v);
std::string_view to_string(Topology t);
std::string_view to_string(BoundHandling b);
std::optional<Variant> parse_variant(std::string_view s);
std::optional<Topology> parse_topology(std::string_view s);
std::optional<BoundHandling> parse_bound_handling(std::string_view s);

}  // namespace blocksim::pso
