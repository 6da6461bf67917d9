#include "tuning/pso/options.hpp"

#include <cmath>
#include <stdexcept>

namespace blocksim::pso {

Options Options::defaults(Variant v) {
  Options o;
  o.variant = v;
  if (v == Variant::constriction) {
    o.c1 = 2.05;
    o.c2 = 2.05;
  }
  return o;
}

void validate(const Options& o) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("PSO options: " + what); };
  if (o.particles == 0) fail("particles must be at least 1");
  if (o.iterations == 0) fail("iterations must be at least 1");
  if (!std::isfinite(o.w_start) || !std::isfinite(o.w_end)) fail("w must be finite");
  if (!(o.c1 >= 0.0) || !(o.c2 >= 0.0) || !std::isfinite(o.c1) || !std::isfinite(o.c2))
    fail("c1 and c2 must be finite and >= 0");
  if (o.variant == Variant::constriction && !(o.c1 + o.c2 > 4.0))
    fail("the constriction variant needs c1 + c2 > 4 (Clerc-Kennedy; usually 2.05 + 2.05)");
  if (!(o.vmax > 0.0)) fail("vmax must be > 0 (a fraction of each range)");
  if (!(o.stall_tolerance >= 0.0)) fail("stall_tolerance must be >= 0");
  if (std::isnan(o.penalty)) fail("penalty must not be NaN");
}

double constriction_factor(double phi) {
  return 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
}

double inertia_weight(const Options& o, std::size_t move) {
  if (o.iterations <= 2) return o.w_start;
  const double f = static_cast<double>(move) / static_cast<double>(o.iterations - 2);
  return o.w_start + (o.w_end - o.w_start) * f;
}

std::string_view to_string(Variant v) {
  switch (v) {
    case Variant::inertia:
      return "inertia";
    case Variant::constriction:
      return "constriction";
    case Variant::random:
      return "random";
  }
  return "inertia";
}
std::string_view to_string(Topology t) {
  return t == Topology::global ? "global" : "ring";
}
std::string_view to_string(BoundHandling b) {
  return b == BoundHandling::clamp ? "clamp" : "reflect";
}

std::optional<Variant> parse_variant(std::string_view s) {
  if (s == "inertia") return Variant::inertia;
  if (s == "constriction") return Variant::constriction;
  if (s == "random") return Variant::random;
  return std::nullopt;
}
std::optional<Topology> parse_topology(std::string_view s) {
  if (s == "global") return Topology::global;
  if (s == "ring") return Topology::ring;
  return std::nullopt;
}
std::optional<BoundHandling> parse_bound_handling(std::string_view s) {
  if (s == "clamp") return BoundHandling::clamp;
  if (s == "reflect") return BoundHandling::reflect;
  return std::nullopt;
}

}  // namespace blocksim::pso
