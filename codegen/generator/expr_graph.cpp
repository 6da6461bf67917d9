#include "codegen/generator/expr_graph.hpp"

#include <bit>

namespace blocksim::codegen {

int ExprGraph::intern(Node n) {
  std::string key = std::to_string(static_cast<int>(n.op)) + ',' + std::to_string(n.a) + ',' +
                    std::to_string(n.b) + ',' + std::to_string(n.c) + ',' +
                    std::to_string(std::bit_cast<std::uint64_t>(n.value)) + ',' + n.name;
  auto [it, fresh] = index_.try_emplace(std::move(key), static_cast<int>(nodes_.size()));
  if (fresh) nodes_.push_back(std::move(n));
  return it->second;
}

int ExprGraph::constant(double v) {
  if (v == 0) v = 0;  // one zero: -0 and +0 fold alike
  return intern(Node{Op::Const, -1, -1, -1, v, {}});
}

int ExprGraph::input(const std::string& name) {
  return intern(Node{Op::Input, -1, -1, -1, 0, name});
}

// The folds below are exact in IEEE arithmetic for finite operands (x + 0 = x, x * 1 = x, x * 0 = 0), so
// generated code differs from the generic kernels only where a model value was snapped to 0 or +-1.
int ExprGraph::add(int a, int b) {
  if (is_const(a, 0)) return b;
  if (is_const(b, 0)) return a;
  if (node(a).op == Op::Const && node(b).op == Op::Const) return constant(node(a).value + node(b).value);
  if (node(b).op == Op::Neg) return sub(a, node(b).a);
  if (node(a).op == Op::Neg) return sub(b, node(a).a);
  if (a > b) std::swap(a, b);  // commutative: one node for a + b and b + a
  return intern(Node{Op::Add, a, b, -1, 0, {}});
}

int ExprGraph::sub(int a, int b) {
  if (is_const(b, 0)) return a;
  if (is_const(a, 0)) return neg(b);
  if (a == b) return constant(0);
  if (node(a).op == Op::Const && node(b).op == Op::Const) return constant(node(a).value - node(b).value);
  if (node(b).op == Op::Neg) return add(a, node(b).a);
  return intern(Node{Op::Sub, a, b, -1, 0, {}});
}

int ExprGraph::mul(int a, int b) {
  if (is_const(a, 0) || is_const(b, 0)) return constant(0);
  if (is_const(a, 1)) return b;
  if (is_const(b, 1)) return a;
  if (is_const(a, -1)) return neg(b);
  if (is_const(b, -1)) return neg(a);
  if (node(a).op == Op::Const && node(b).op == Op::Const) return constant(node(a).value * node(b).value);
  if (node(a).op == Op::Neg && node(b).op == Op::Neg) return mul(node(a).a, node(b).a);
  if (node(a).op == Op::Neg) return neg(mul(node(a).a, b));
  if (node(b).op == Op::Neg) return neg(mul(a, node(b).a));
  if (a > b) std::swap(a, b);
  return intern(Node{Op::Mul, a, b, -1, 0, {}});
}

int ExprGraph::div(int a, int b) {
  if (is_const(a, 0)) return constant(0);
  if (is_const(b, 1)) return a;
  return intern(Node{Op::Div, a, b, -1, 0, {}});
}

int ExprGraph::neg(int a) {
  if (node(a).op == Op::Const) return constant(-node(a).value);
  if (node(a).op == Op::Neg) return node(a).a;
  if (node(a).op == Op::Sub) return sub(node(a).b, node(a).a);
  return intern(Node{Op::Neg, a, -1, -1, 0, {}});
}

int ExprGraph::sin(int a) {
  if (is_const(a, 0)) return constant(0);
  return intern(Node{Op::Sin, a, -1, -1, 0, {}});
}

int ExprGraph::cos(int a) {
  if (is_const(a, 0)) return constant(1);
  return intern(Node{Op::Cos, a, -1, -1, 0, {}});
}

int ExprGraph::coulomb(int v, int pos, int neg_level) {
  if (is_const(pos, 0) && is_const(neg_level, 0)) return constant(0);
  return intern(Node{Op::Coulomb, v, pos, neg_level, 0, {}});
}

}  // namespace blocksim::codegen
