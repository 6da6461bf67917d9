#include "codegen/generator/emit_cpp.hpp"

#include <charconv>
#include <cmath>

namespace blocksim::codegen {

std::string literal(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return v < 0 ? "(" + s + ")" : s;
}

namespace {

std::string operand(const ExprGraph& g, int id) {
  const Node& n = g.node(id);
  if (n.op == Op::Const) return literal(n.value);
  if (n.op == Op::Input) return n.name;
  return "t" + std::to_string(id);
}

std::string expression(const ExprGraph& g, const Node& n) {
  const auto a = [&] { return operand(g, n.a); };
  const auto b = [&] { return operand(g, n.b); };
  switch (n.op) {
    case Op::Add:
      return a() + " + " + b();
    case Op::Sub:
      return a() + " - " + b();
    case Op::Mul:
      return a() + " * " + b();
    case Op::Div:
      return a() + " / " + b();
    case Op::Neg:
      return "-" + a();
    case Op::Sqrt:
      return "std::sqrt(" + a() + ")";
    case Op::Sin:
      return "std::sin(" + a() + ")";
    case Op::Cos:
      return "std::cos(" + a() + ")";
    case Op::Coulomb:
      return a() + " > 0 ? " + b() + " : (" + a() + " < 0 ? " + operand(g, n.c) + " : 0.0)";
    case Op::Const:
    case Op::Input:
      break;  // printed inline by operand(), never as a statement
  }
  return {};
}

}  // namespace

void emit_body(std::ostream& os, const ExprGraph& g, const std::vector<Assignment>& assignments,
               const std::vector<Sym>& positive) {
  // What the outputs need: operands always have smaller ids than their node, so one backward sweep marks
  // everything and one forward sweep prints it in dependency order.
  std::vector<char> needed(g.size(), 0);
  for (const auto& a : assignments) needed[static_cast<size_t>(a.value.id)] = 1;
  for (const auto& p : positive) needed[static_cast<size_t>(p.id)] = 1;
  for (size_t i = g.size(); i-- > 0;) {
    if (!needed[i]) continue;
    const Node& n = g.node(static_cast<int>(i));
    for (int operand_id : {n.a, n.b, n.c}) {
      if (operand_id >= 0) needed[static_cast<size_t>(operand_id)] = 1;
    }
  }
  for (size_t i = 0; i < g.size(); ++i) {
    const Node& n = g.node(static_cast<int>(i));
    if (!needed[i] || n.op == Op::Const || n.op == Op::Input) continue;
    os << "  const double t" << i << " = " << expression(g, n) << ";\n";
  }
  if (!positive.empty()) {
    os << "  if (";
    for (size_t k = 0; k < positive.size(); ++k) {
      const std::string p = operand(g, positive[k].id);
      os << (k ? " ||\n      " : "") << "!(" << p << " > 0) || !std::isfinite(" << p << ")";
    }
    os << ")\n    return false;\n";
  }
  for (const auto& a : assignments) os << "  " << a.target << " = " << operand(g, a.value.id) << ";\n";
  if (!positive.empty()) os << "  return true;\n";
}

}  // namespace blocksim::codegen
