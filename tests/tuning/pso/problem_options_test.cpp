#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tuning/pso/options.hpp"
#include "tuning/pso/problem.hpp"

namespace blocksim::pso {
namespace {

Problem good() {
  Problem p;
  p.lower = {0.0, 1.0};
  p.upper = {1.0, 100.0};
  p.log_scale = {false, true};
  p.objective = [](std::span<const double>) { return 0.0; };
  return p;
}

std::string why(const Problem& p) {
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ProblemValidation, AcceptsAGoodProblemAndNamesWhatIsWrong) {
  EXPECT_EQ(why(good()), "");
  Problem p = good();
  p.upper[0] = 0.0;
  EXPECT_NE(why(p).find("x[0]"), std::string::npos);
  p = good();
  p.names = {"kp", "mu"};
  p.lower[1] = 0.0;
  EXPECT_NE(why(p).find("mu is log scale"), std::string::npos);
  p = good();
  p.upper.pop_back();
  EXPECT_NE(why(p), "");
  p = good();
  p.log_scale = {true};
  EXPECT_NE(why(p), "");
  p = good();
  p.lower[0] = -std::numeric_limits<double>::infinity();
  EXPECT_NE(why(p), "");
  p = good();
  p.objective = nullptr;
  EXPECT_NE(why(p), "");
  EXPECT_NE(why(Problem{}), "");
}

TEST(ProblemValidation, SearchSpaceOfLogDimensions) {
  const Problem p = good();
  EXPECT_EQ(search_lower(p, 0), 0.0);
  EXPECT_DOUBLE_EQ(search_upper(p, 1), std::log(100.0));
  EXPECT_DOUBLE_EQ(to_user(p, 1, std::log(10.0)), 10.0);
  EXPECT_EQ(to_user(p, 0, 2.0), 1.0);  // clamped
}

TEST(OptionsValidation, DefaultsAreThePapersAndValid) {
  const Options o;
  EXPECT_EQ(o.particles, 20u);
  EXPECT_EQ(o.iterations, 100u);
  EXPECT_EQ(o.variant, Variant::inertia);
  EXPECT_EQ(o.w_start, 0.9);
  EXPECT_EQ(o.w_end, 0.4);
  EXPECT_EQ(o.c1, 2.0);
  EXPECT_EQ(o.c2, 2.0);
  EXPECT_NO_THROW(validate(o));
  const Options c = Options::defaults(Variant::constriction);
  EXPECT_EQ(c.c1, 2.05);
  EXPECT_EQ(c.c2, 2.05);
  EXPECT_NO_THROW(validate(c));
}

TEST(OptionsValidation, RejectsBadValues) {
  auto bad = [](auto change) {
    Options o;
    change(o);
    EXPECT_THROW(validate(o), std::invalid_argument);
  };
  bad([](Options& o) { o.particles = 0; });
  bad([](Options& o) { o.iterations = 0; });
  bad([](Options& o) { o.c1 = -1; });
  bad([](Options& o) { o.vmax = 0; });
  bad([](Options& o) { o.w_start = std::nan(""); });
  bad([](Options& o) { o.penalty = std::nan(""); });
  bad([](Options& o) { o.stall_tolerance = -1; });
  bad([](Options& o) {
    o.variant = Variant::constriction;
    o.c1 = o.c2 = 2.0;  // phi = 4: chi undefined (Clerc-Kennedy need phi > 4)
  });
}

TEST(OptionsValidation, NamesRoundTrip) {
  for (const Variant v : {Variant::inertia, Variant::constriction}) EXPECT_EQ(parse_variant(to_string(v)), v);
  for (const Topology t : {Topology::global, Topology::ring}) EXPECT_EQ(parse_topology(to_string(t)), t);
  for (const BoundHandling b : {BoundHandling::clamp, BoundHandling::reflect})
    EXPECT_EQ(parse_bound_handling(to_string(b)), b);
  EXPECT_FALSE(parse_variant("fips").has_value());
  EXPECT_FALSE(parse_topology("star").has_value());
  EXPECT_FALSE(parse_bound_handling("wrap").has_value());
}

}  // namespace
}  // namespace blocksim::pso
