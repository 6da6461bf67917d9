// Units in column headers: `name[unit]` and `name (unit)`.
#include "util/column_name.hpp"

#include <gtest/gtest.h>

namespace blocksim {
namespace {

TEST(ColumnName, SplitsBracketAndParenthesisUnits) {
  EXPECT_EQ(split_unit("tau1[Nm]").name, "tau1");
  EXPECT_EQ(split_unit("tau1[Nm]").unit, "Nm");
  EXPECT_EQ(split_unit("q1 (rad)").name, "q1");
  EXPECT_EQ(split_unit("q1 (rad)").unit, "rad");
  EXPECT_EQ(split_unit(" v [m/s] ").unit, "m/s");
  EXPECT_EQ(split_unit(" v [m/s] ").name, "v");
}

TEST(ColumnName, NoUnit) {
  EXPECT_EQ(split_unit("q1").name, "q1");
  EXPECT_EQ(split_unit("q1").unit, "");
  EXPECT_EQ(split_unit("[rad]").name, "[rad]");  // nothing left for a name
  EXPECT_EQ(split_unit("x()").unit, "");
}

TEST(ColumnName, VectorIndexIsNotAUnit) {
  EXPECT_EQ(split_unit("plant.q[2]").name, "plant.q[2]");
  EXPECT_EQ(split_unit("plant.q[2]").unit, "");
  EXPECT_EQ(split_unit("plant.q[2][rad]").name, "plant.q[2]");
  EXPECT_EQ(split_unit("plant.q[2][rad]").unit, "rad");
}

TEST(ColumnName, ReferenceName) {
  EXPECT_EQ(reference_name_for("q1[rad]"), "q1_ref");
  EXPECT_EQ(reference_name_for("q1"), "q1_ref");
}

}  // namespace
}  // namespace blocksim
