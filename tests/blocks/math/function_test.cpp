#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/block_harness.hpp"

namespace blocksim {
namespace {

using testing::BlockHarness;
using testing::expect_input_errors;
using testing::make_block;
using testing::make_params;

TEST(FunctionBlock, ExpressionOverInputComponents) {
  BlockHarness h(make_block("function", "{expr: 'u0*u1 + sin(u2)'}"), {3});
  ASSERT_EQ(h.output_width(0), 1);
  h.set_input(0, {2, 3, 0.5});
  EXPECT_NEAR(h.outputs(0)[0], 6.479425538604203, 1e-14);  // 6 + sin(0.5)
}

// The parser reads variables bound at finalize(): each evaluation must see the current input.
TEST(FunctionBlock, FollowsTheInputFromCallToCall) {
  BlockHarness h(make_block("function", "{expr: 'u0^2 - u1'}"), {2});
  h.set_input(0, {3, 1});
  EXPECT_EQ(h.outputs(0)[0], 8);
  h.set_input(0, {-2, 10});
  EXPECT_EQ(h.outputs(0)[0], -6);
}

TEST(FunctionBlock, ScalarInputMayBeCalledU) {
  BlockHarness h(make_block("function", "{expr: 'pi*u + u0'}"), {1});
  h.set_input(0, {2});
  EXPECT_NEAR(h.outputs(0)[0], 2 * M_PI + 2, 1e-14);
}

TEST(FunctionBlock, ReadsDiagramParametersAsDollarNames) {
  Params p = make_params("f");
  p.set("expr", Value::string("$k*u0 + $offset"));
  p.set_diagram_parameters({{"k", 2.5}, {"offset", -1}});
  BlockHarness h(make_block("function", p), {1});
  h.set_input(0, {4});
  EXPECT_EQ(h.outputs(0)[0], 9);
}

TEST(FunctionBlock, ComponentBeyondTheInputWidthIsAnInputError) {
  try {
    BlockHarness h(make_block("function", "{expr: 'u0 + u3'}"), {3});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("parameter 'expr'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("u0…u2"), std::string::npos) << msg;
  }
}

TEST(FunctionBlock, SyntaxErrorsAndMissingExpressionAreInputErrors) {
  EXPECT_THROW(BlockHarness(make_block("function", "{expr: 'u0 +'}"), {1}), InputError);
  EXPECT_THROW(BlockHarness(make_block("function", "{expr: '$nope*u0'}"), {1}), InputError);
  expect_input_errors("function", {"{}", "{expr: ' '}"});
}

}  // namespace
}  // namespace blocksim
