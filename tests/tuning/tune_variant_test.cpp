// `blocksim tune --variant` (TuneArgs::variant): overriding pso.variant gives exactly the tuning of a spec
// that names that variant (constriction with its own c1 = c2 = 2.05, not the spec's c1 = c2 = 2), and naming
// the spec's own variant changes nothing.
#include <gtest/gtest.h>

#include <sstream>

#include "tests/tuning/tune_helpers.hpp"
#include "tuning/tuner.hpp"

namespace blocksim::tuning {
namespace {

using testing::TempDir;

pso::RunResult tune(const std::string& spec, const std::string& out, std::optional<pso::Variant> variant) {
  const TuneArgs a{.spec = spec, .out = out, .variant = variant, .threads = 1, .plot = false, .quiet = true};
  std::ostringstream o, e;
  return run_tune(a, o, e).result;
}

void expect_same(const pso::RunResult& a, const pso::RunResult& b) {
  EXPECT_EQ(a.best_value, b.best_value);  // bit for bit
  ASSERT_EQ(a.best_position.size(), b.best_position.size());
  for (size_t d = 0; d < a.best_position.size(); ++d) EXPECT_EQ(a.best_position[d], b.best_position[d]);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(TuneVariant, OverrideEqualsASpecThatNamesTheVariant) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  // The plain spec has w = [0.9, 0.4], c1 = c2 = 2 (the inertia defaults).
  const std::string plain = dir.write("plain.yaml", testing::pd_spec("pd.yaml", 6, 5));
  std::string text = testing::pd_spec("pd.yaml", 6, 5);
  for (const char* v : {"constriction", "random"}) {
    const std::string named_text =
        std::string(text).replace(text.find("pso: {"), 6, std::string("pso: {variant: ") + v + ", ");
    const std::string named = dir.write(std::string(v) + ".yaml", named_text);
    const auto variant = pso::parse_variant(v);
    const pso::RunResult by_flag = tune(plain, dir.file(std::string("flag_") + v), variant);
    const pso::RunResult by_spec = tune(named, dir.file(std::string("spec_") + v), std::nullopt);
    SCOPED_TRACE(v);
    expect_same(by_flag, by_spec);
  }
  // The spec's own variant: no change, and another variant does change the result.
  const pso::RunResult base = tune(plain, dir.file("base"), std::nullopt);
  expect_same(tune(plain, dir.file("inertia"), pso::Variant::inertia), base);
  EXPECT_NE(tune(plain, dir.file("random"), pso::Variant::random).best_value, base.best_value);
}

}  // namespace
}  // namespace blocksim::tuning
