#pragma once
// Block and diagram parameter values as written in YAML, evaluated per run against the diagram parameters.
// A value is a number, a list (vector), a list of lists (matrix), a `$name` reference, or a string holding an
// arithmetic expression over diagram parameters (muparser), e.g. "1/$m" or "2*pi*$f".
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "blocks/framework/params.hpp"
#include "blocks/framework/value.hpp"

namespace blocksim {

struct ParamExpr {
  enum class Kind { Number, Text, List };
  Kind kind = Kind::Number;
  double number = 0;
  std::string text;  // Text: the string; Number: the original spelling
  bool quoted = false;
  std::vector<ParamExpr> items;
  SourceLoc loc;
};

// Values of the diagram parameters visible where an expression is evaluated.
using ScopeValues = std::map<std::string, Value>;

ParamExpr parse_param_expr(const YAML::Node& node, const std::string& file);
// A --set value: YAML flow text ("2", "[1, 2]", "1/$m").
ParamExpr parse_param_text(const std::string& text, const SourceLoc& loc);

// Names of the diagram parameters an expression refers to ($name), in order, with repeats.
std::vector<std::string> referenced_parameters(const ParamExpr& expr);

// Evaluates for a parameter of type `type` (Real/Vector/Matrix/... or Matrix for "any numbers").
// `where` ("block 'g', parameter 'k'") begins the messages of values of the wrong kind.
Value evaluate(const ParamExpr& expr, ParamType type, const ScopeValues& scope,
               const std::string& where = "");
// Evaluates a number-valued expression (diagram parameters): scalar, vector or matrix.
Value evaluate_numbers(const ParamExpr& expr, const ScopeValues& scope);

// Checks a Value against its schema (shape and bounds); throws InputError at the value.
void check_against_spec(const Value& v, const ParamSpec& spec, const std::string& block_name);

}  // namespace blocksim
