#include "scheduler/param_expr.hpp"

#include <muParser.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "util/number_format.hpp"
#include "util/yaml_util.hpp"

namespace blocksim {

namespace {

// The whole text as a number. Underflow (1e-400) reads as the nearest double (0); overflow (1e400) is caught
// before this by number_out_of_range, so it is reported as such rather than as an unknown expression.
bool parse_double(const std::string& s, double& out) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// Names written as `$name` inside an expression.
std::vector<std::pair<std::string, size_t>> referenced_names(const std::string& text) {
  std::vector<std::pair<std::string, size_t>> out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '$') continue;
    size_t j = i + 1;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
    out.emplace_back(text.substr(i + 1, j - i - 1), i);
  }
  return out;
}

std::vector<std::string> scope_names(const ScopeValues& scope) {
  std::vector<std::string> names;
  for (const auto& [name, v] : scope) names.push_back(name);
  return names;
}

[[noreturn]] void unknown_name(const std::string& name, const SourceLoc& loc, const ScopeValues& scope) {
  InputError err(loc, "unknown diagram parameter '$" + name + "'");
  const std::string guess = closest_match(name, scope_names(scope));
  if (!guess.empty()) err.add_note("did you mean '$" + guess + "'?");
  throw err;
}

double eval_scalar_text(const std::string& text, const SourceLoc& loc, const ScopeValues& scope) {
  const auto names = referenced_names(text);
  std::vector<double> storage(names.size());
  mu::Parser parser;
  try {
    parser.DefineNameChars("0123456789_abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ$");
    parser.DefineConst("pi", M_PI);
    parser.DefineConst("e", M_E);
    for (size_t i = 0; i < names.size(); ++i) {
      const auto& [name, pos] = names[i];
      auto it = scope.find(name);
      if (name.empty()) throw InputError(loc, "'$' must be followed by a parameter name");
      if (it == scope.end()) unknown_name(name, loc, scope);
      if (!it->second.is_scalar()) {
        throw InputError(
            loc, "parameter '$" + name + "' is not a single number and cannot be used in an expression");
      }
      storage[i] = it->second.numbers(0, 0);
      parser.DefineVar("$" + name, &storage[i]);
    }
    parser.SetExpr(text);
    const double v = parser.Eval();
    if (!std::isfinite(v)) throw InputError(loc, "expression '" + text + "' is not a finite number");
    return v;
  } catch (const mu::Parser::exception_type& e) {
    InputError err(loc, "cannot evaluate '" + text + "': " + e.GetMsg());
    // A bare word ("fast", or "m" for "$m"): say what a value may be, and spot a parameter missing its '$'.
    const std::string token = e.GetToken();
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && !token.empty() && token[0] != '$') {
      if (scope.count(token))
        err.add_note("diagram parameters are written with a '$': did you mean '$" + token + "'?");
      else
        err.add_note("a value is a number, a list, a $parameter or an expression such as \"2*pi*$f\"");
    }
    throw err;
  }
}

Value eval_list(const ParamExpr& expr, const ScopeValues& scope) {
  if (expr.items.empty()) return Value::vector(Eigen::VectorXd(0), expr.loc);
  const bool nested = expr.items.front().kind == ParamExpr::Kind::List;
  if (!nested) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(expr.items.size()));
    for (size_t i = 0; i < expr.items.size(); ++i) {
      const Value item = evaluate_numbers(expr.items[i], scope);
      if (!item.is_scalar()) throw InputError(expr.items[i].loc, "expected a number in this list");
      v(static_cast<Eigen::Index>(i)) = item.numbers(0, 0);
    }
    return Value::vector(v, expr.loc);
  }
  const size_t rows = expr.items.size(), cols = expr.items.front().items.size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  for (size_t r = 0; r < rows; ++r) {
    const ParamExpr& row = expr.items[r];
    if (row.kind != ParamExpr::Kind::List || row.items.size() != cols) {
      throw InputError(row.loc, "matrix rows must all be lists of " + std::to_string(cols) + " numbers");
    }
    for (size_t c = 0; c < cols; ++c) {
      const Value item = evaluate_numbers(row.items[c], scope);
      if (!item.is_scalar()) throw InputError(row.items[c].loc, "expected a number in this matrix");
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = item.numbers(0, 0);
    }
  }
  return Value::matrix(m, expr.loc);
}

std::string text_of(const ParamExpr& e) {
  return e.text;
}

}  // namespace

ParamExpr parse_param_expr(const YAML::Node& node, const std::string& file) {
  ParamExpr e;
  e.loc = loc_of(node, file);
  if (node.IsSequence()) {
    e.kind = ParamExpr::Kind::List;
    for (const auto& item : node) e.items.push_back(parse_param_expr(item, file));
    return e;
  }
  if (node.IsMap())
    throw InputError(e.loc, "a parameter value must be a number, a list or a string, not a map");
  if (!node.IsScalar()) throw InputError(e.loc, "missing parameter value");
  e.text = node.Scalar();
  e.quoted = node.Tag() == "!";
  double v = 0;
  if (!e.quoted && number_out_of_range(e.text)) {
    throw InputError(e.loc, "'" + e.text + "' is beyond the range of numbers (about ±1.8e308)");
  }
  if (!e.quoted && YAML::convert<double>::decode(node, v) && parse_double(e.text, v)) {
    if (!std::isfinite(v)) throw InputError(e.loc, "'" + e.text + "' is not a finite number");
    e.kind = ParamExpr::Kind::Number;
    e.number = v;
  } else if (!e.quoted && (e.text == ".inf" || e.text == "-.inf" || e.text == ".nan" || e.text == ".NaN" ||
                           e.text == "nan" || e.text == "inf" || e.text == "-inf")) {
    throw InputError(e.loc, "'" + e.text + "' is not a finite number");
  } else {
    e.kind = ParamExpr::Kind::Text;
  }
  return e;
}

ParamExpr parse_param_text(const std::string& text, const SourceLoc& loc) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(loc, "malformed value '" + text + "': " + e.msg);
  }
  if (!node || node.IsNull()) throw InputError(loc, "empty value");
  ParamExpr e = parse_param_expr(node, loc.file);
  // Locations inside a --set value are the --set itself.
  std::function<void(ParamExpr&)> relocate = [&](ParamExpr& p) {
    p.loc = loc;
    for (auto& i : p.items) relocate(i);
  };
  relocate(e);
  return e;
}

std::vector<std::string> referenced_parameters(const ParamExpr& expr) {
  std::vector<std::string> out;
  if (expr.kind == ParamExpr::Kind::Text) {
    for (auto& [name, pos] : referenced_names(expr.text)) out.push_back(std::move(name));
  }
  for (const auto& item : expr.items) {
    for (auto& name : referenced_parameters(item)) out.push_back(std::move(name));
  }
  return out;
}

Value evaluate_numbers(const ParamExpr& expr, const ScopeValues& scope) {
  switch (expr.kind) {
    case ParamExpr::Kind::Number:
      return Value::scalar(expr.number, expr.loc);
    case ParamExpr::Kind::List:
      return eval_list(expr, scope);
    case ParamExpr::Kind::Text:
      break;
  }
  const std::string& t = expr.text;
  const auto names = referenced_names(t);
  if (names.size() == 1 && names[0].second == 0 && names[0].first.size() + 1 == t.size()) {
    auto it = scope.find(names[0].first);
    if (it == scope.end()) unknown_name(names[0].first, expr.loc, scope);
    Value v = it->second;
    v.loc = expr.loc;
    return v;
  }
  return Value::scalar(eval_scalar_text(t, expr.loc, scope), expr.loc);
}

Value evaluate(const ParamExpr& expr, ParamType type, const ScopeValues& scope, const std::string& where) {
  const std::string prefix = where.empty() ? "" : where + ": ";
  switch (type) {
    case ParamType::String:
    case ParamType::Path:
      if (expr.kind == ParamExpr::Kind::List)
        throw InputError(expr.loc, prefix + "expected text, got a list");
      return Value::string(text_of(expr), expr.loc);
    case ParamType::StringList: {
      if (expr.kind != ParamExpr::Kind::List) return Value::strings({text_of(expr)}, expr.loc);
      std::vector<std::string> out;
      for (const auto& i : expr.items) {
        if (i.kind == ParamExpr::Kind::List) throw InputError(i.loc, prefix + "expected a name, got a list");
        out.push_back(text_of(i));
      }
      return Value::strings(std::move(out), expr.loc);
    }
    case ParamType::Bool:
      if (expr.kind == ParamExpr::Kind::Text && !expr.quoted &&
          (expr.text == "true" || expr.text == "false" || expr.text == "yes" || expr.text == "no" ||
           expr.text == "on" || expr.text == "off")) {
        return Value::string(expr.text, expr.loc);
      }
      return evaluate_numbers(expr, scope);
    default:
      return evaluate_numbers(expr, scope);
  }
}

void check_against_spec(const Value& v, const ParamSpec& spec, const std::string& block_name) {
  const std::string where = "block '" + block_name + "', parameter '" + spec.name + "'";
  const bool numeric = spec.type == ParamType::Real || spec.type == ParamType::Integer ||
                       spec.type == ParamType::Vector || spec.type == ParamType::Matrix;
  if (numeric && v.kind != Value::Kind::Numbers)
    throw InputError(v.loc, where + ": expected a number, got text");
  if (v.kind != Value::Kind::Numbers) return;
  const auto& m = v.numbers;
  if ((spec.type == ParamType::Real || spec.type == ParamType::Integer) && m.size() != 1) {
    throw InputError(v.loc, where + ": expected one number, got " + std::to_string(m.size()));
  }
  if (spec.type == ParamType::Vector && v.is_matrix && m.rows() != 1 && m.cols() != 1) {
    throw InputError(v.loc, where + ": expected a vector, got a " + std::to_string(m.rows()) + "x" +
                                std::to_string(m.cols()) + " matrix");
  }
  if (spec.type == ParamType::Integer && m(0, 0) != std::floor(m(0, 0))) {
    throw InputError(v.loc, where + ": expected a whole number, got " + format_number(m(0, 0)));
  }
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    const double x = m.data()[i];
    if (x < spec.lower || x > spec.upper) {
      std::string range = "[" + format_number(spec.lower) + ", " + format_number(spec.upper) + "]";
      throw InputError(v.loc, where + ": " + format_number(x) + " is outside its range " + range);
    }
  }
}

}  // namespace blocksim
