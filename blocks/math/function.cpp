// y = expr(u0, u1, …, $params): one arithmetic expression (muparser) over the input's components.
#include "blocks/framework/registry.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "blocks/math/port_widths.hpp"

namespace blocksim {

namespace {

class Function final : public Block {
 public:
  explicit Function(const Params& p) : expr_(p.string("expr")) {
    if (expr_.find_first_not_of(" \t") == std::string::npos) p.fail("expr", "is empty");
    add_input("u", kInherit, {"its components are u0, u1, …"});
    add_output("y", 1, {"the value of expr"});
  }

  // The parser is set up here, once the input width (the number of variables u0…u{n-1}) is known, and the
  // expression is compiled by evaluating it once, so syntax errors and unknown names are input errors and
  // outputs() never allocates.
  void finalize(std::span<int> in, std::span<const int> /*out*/, const Params& p) override {
    const int n = in[0];
    u_.assign(static_cast<size_t>(n), 0.0);  // never resized again: the parser holds pointers into it
    try {
      parser_.ClearVar();
      parser_.ClearConst();
      parser_.DefineNameChars("0123456789_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ$");
      parser_.DefineConst("pi", M_PI);
      parser_.DefineConst("e", M_E);
      for (const auto& [name, value] : p.diagram_parameters()) parser_.DefineConst("$" + name, value);
      for (int i = 0; i < n; ++i)
        parser_.DefineVar(numbered("u", static_cast<size_t>(i)), &u_[static_cast<size_t>(i)]);
      if (n == 1) parser_.DefineVar("u", &u_[0]);  // a scalar input may also be called u
      parser_.SetExpr(expr_);
      parser_.Eval();
    } catch (const mu::Parser::exception_type& e) {
      const std::string vars = n == 1 ? "u0 (or u)" : "u0…u" + std::to_string(n - 1);
      p.fail("expr", "cannot evaluate '" + expr_ + "': " + e.GetMsg() + " (the input has width " +
                         std::to_string(n) + ": its components are " + vars + ")");
    }
  }

  void outputs(const BlockIo& io) const override {
    const auto u = io.in(0);
    std::copy(u.begin(), u.end(), u_.begin());
    io.out(0)[0] = parser_.Eval();
  }

 private:
  std::string expr_;
  mu::Parser parser_;
  // The variables u0…u{n-1} the parser reads: outputs() copies the input here before Eval(). It is a
  // per-Context evaluation cache, not state — a Block instance belongs to one Context, and the values are
  // overwritten before every use — so it may change in the const outputs(). (muparser 2.3's Eval() is const
  // itself and keeps its own evaluation stack in mutable members.)
  mutable std::vector<double> u_;
};

}  // namespace

BlockInfo function_info() {
  return {.type = "function",
          .doc = R"(y = expr, an arithmetic expression (muparser syntax: + - * / ^, sin, cos, tan, exp,
              log, sqrt, abs, min, max, sign, rint, a ? b : c, …) over the components u0, u1, … of the
              input u (a scalar input may also be called u), the diagram parameters as $name, and pi, e.
              Output width 1.)",
          .params = {required_param("expr", ParamType::String, "the expression, e.g. \"u0*sin(u1) + $k\"")},
          .sample_time = SampleTime::Inherited,
          .example = "{expr: 'u0^2 + sin(u1)'}",
          .make = factory<Function>};
}

}  // namespace blocksim
