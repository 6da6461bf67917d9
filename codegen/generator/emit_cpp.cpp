#include "codegen/generator/emit_cpp.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>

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

// Rough latencies (cycles) of the operations on a current x86 core; only their proportions matter.
int latency(Op op) {
  switch (op) {
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
      return 4;
    case Op::Neg:
      return 1;
    case Op::Div:
      return 14;
    case Op::Sin:
    case Op::Cos:
      return 40;
    case Op::Coulomb:
      return 6;
    case Op::Const:
    case Op::Input:
      break;
  }
  return 0;
}

// The order to print the needed statements in: list scheduling on a model machine that starts two
// operations per cycle, each when its operands are done, the one with the longest path to an output first.
// Dependency order alone (the order the algorithm built the nodes) leaves long serial chains - the
// factorization in fdyn - bunched at the end, where the processor's reordering window cannot fill their
// latency with the independent work that came before; interleaved, it can.
std::vector<int> schedule(const ExprGraph& g, const std::vector<char>& needed,
                          const std::vector<char>& printed) {
  const size_t size = g.size();
  const auto is_statement = [&](size_t i) {
    const Op op = g.node(static_cast<int>(i)).op;
    return needed[i] && !printed[i] && op != Op::Const && op != Op::Input;
  };
  const auto operands = [&](size_t i) {
    const Node& n = g.node(static_cast<int>(i));
    return std::array<int, 3>{n.a, n.b, n.c};
  };
  std::vector<int> height(size, 0), waiting(size, 0), ready_at(size, 0);
  std::vector<std::vector<int>> users(size);
  for (size_t i = size; i-- > 0;) {  // users have larger ids than their operands
    if (!is_statement(i)) continue;
    height[i] += latency(g.node(static_cast<int>(i)).op);
    for (int o : operands(i)) {
      if (o < 0 || !is_statement(static_cast<size_t>(o))) continue;
      const auto k = static_cast<size_t>(o);
      height[k] = std::max(height[k], height[i]);
      users[k].push_back(static_cast<int>(i));
      ++waiting[i];
    }
  }
  using Timed = std::pair<int, int>;  // (time its operands are done, id), earliest first
  std::priority_queue<Timed, std::vector<Timed>, std::greater<>> pending;
  const auto by_height = [&](int a, int b) {
    const auto ka = static_cast<size_t>(a), kb = static_cast<size_t>(b);
    return height[ka] != height[kb] ? height[ka] < height[kb] : a > b;  // ties: the older node first
  };
  std::priority_queue<int, std::vector<int>, decltype(by_height)> available(by_height);
  for (size_t i = 0; i < size; ++i) {
    if (is_statement(i) && waiting[i] == 0) pending.push({0, static_cast<int>(i)});
  }
  constexpr int kIssueWidth = 2;
  std::vector<int> order;
  for (int cycle = 0; !pending.empty() || !available.empty(); ++cycle) {
    if (available.empty() && pending.top().first > cycle) cycle = pending.top().first;
    while (!pending.empty() && pending.top().first <= cycle) {
      available.push(pending.top().second);
      pending.pop();
    }
    for (int issued = 0; issued < kIssueWidth && !available.empty(); ++issued) {
      const int i = available.top();
      available.pop();
      order.push_back(i);
      const int done = cycle + latency(g.node(i).op);
      for (int u : users[static_cast<size_t>(i)]) {
        const auto k = static_cast<size_t>(u);
        ready_at[k] = std::max(ready_at[k], done);
        if (--waiting[k] == 0) pending.push({ready_at[k], u});
      }
    }
  }
  return order;
}

bool is_trig(const Node& n) {
  return n.op == Op::Sin || n.op == Op::Cos;
}

// The sines and cosines of all the angles first, in one sincos_batch call (codegen/sincos_batch.hpp), after
// the statements the angles themselves need (q[k] + offset). Marks what it printed.
void emit_trig(std::ostream& os, const ExprGraph& g, const std::vector<char>& needed,
               std::vector<char>& printed) {
  std::vector<int> angles;
  std::vector<char> before(g.size(), 0);
  for (size_t i = 0; i < g.size(); ++i) {
    const Node& n = g.node(static_cast<int>(i));
    if (!needed[i] || !is_trig(n)) continue;
    if (std::find(angles.begin(), angles.end(), n.a) == angles.end()) angles.push_back(n.a);
    before[static_cast<size_t>(n.a)] = 1;
  }
  if (angles.empty()) return;
  for (size_t i = g.size(); i-- > 0;) {
    if (!before[i]) continue;
    const Node& n = g.node(static_cast<int>(i));
    if (is_trig(n)) throw std::logic_error("emit_trig: an angle that depends on a sine or cosine");
    for (int o : {n.a, n.b, n.c})
      if (o >= 0) before[static_cast<size_t>(o)] = 1;
  }
  for (size_t i = 0; i < g.size(); ++i) {
    const Op op = g.node(static_cast<int>(i)).op;
    if (!before[i] || op == Op::Const || op == Op::Input) continue;
    os << "  const double t" << i << " = " << expression(g, g.node(static_cast<int>(i))) << ";\n";
    printed[i] = 1;
  }
  os << "  const double angle[" << angles.size() << "] = {";
  for (size_t k = 0; k < angles.size(); ++k) os << (k ? ", " : "") << operand(g, angles[k]);
  os << "};\n  double sin_angle[" << angles.size() << "], cos_angle[" << angles.size() << "];\n";
  os << "  sincos_batch(angle, sin_angle, cos_angle);\n";
  for (size_t i = 0; i < g.size(); ++i) {
    const Node& n = g.node(static_cast<int>(i));
    if (!needed[i] || !is_trig(n)) continue;
    const auto k = std::find(angles.begin(), angles.end(), n.a) - angles.begin();
    os << "  const double t" << i << " = " << (n.op == Op::Sin ? "sin_angle[" : "cos_angle[") << k << "];\n";
    printed[i] = 1;
  }
}

}  // namespace

void emit_body(std::ostream& os, const ExprGraph& g, const std::vector<Assignment>& assignments,
               const std::vector<Sym>& positive) {
  // What the outputs need: operands always have smaller ids than their node, so one backward sweep marks
  // everything.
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
  std::vector<char> printed(g.size(), 0);
  emit_trig(os, g, needed, printed);
  for (int i : schedule(g, needed, printed))
    os << "  const double t" << i << " = " << expression(g, g.node(i)) << ";\n";
  for (const auto& a : assignments) os << "  " << a.target << " = " << operand(g, a.value.id) << ";\n";
  if (positive.empty()) return;
  // After the assignments, so that what does not depend on the pivots (a controller's torque) is written
  // whatever they are.
  os << "  return ";
  for (size_t k = 0; k < positive.size(); ++k) {
    const std::string p = operand(g, positive[k].id);
    os << (k ? " &&\n         " : "") << "(" << p << " > 0) && std::isfinite(" << p << ")";
  }
  os << ";\n";
}

}  // namespace blocksim::codegen
