#pragma once
// The symbolic side of the code generator: an expression DAG in which every node is built once (hash-consed,
// so common subexpressions are shared) and folded where a factor is exactly 0 or 1. The dynamics algorithms
// run over it with `Sym` values in place of doubles; what they leave in the graph is the straight-line code
// of one robot (codegen/generator/emit_cpp.hpp prints it).
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace blocksim::codegen {

enum class Op : std::uint8_t {
  Const,    // value
  Input,    // name: an argument or a model field, printed as is ("q[2]", "m.jf[1].m")
  Add,      // a + b
  Sub,      // a - b
  Mul,      // a * b
  Div,      // a / b
  Neg,      // -a
  Sin,      // sin(a)
  Cos,      // cos(a)
  Coulomb,  // a > 0 ? b : a < 0 ? c : 0 (a drive's Coulomb friction; b, c are its two levels)
};

struct Node {
  Op op = Op::Const;
  int a = -1, b = -1, c = -1;
  double value = 0;  // Const
  std::string name;  // Input
};

class ExprGraph {
 public:
  int constant(double v);
  int input(const std::string& name);
  int add(int a, int b);
  int sub(int a, int b);
  int mul(int a, int b);
  int div(int a, int b);
  int neg(int a);
  int sin(int a);
  int cos(int a);
  int coulomb(int v, int pos, int neg_level);

  const Node& node(int id) const { return nodes_[static_cast<size_t>(id)]; }
  size_t size() const { return nodes_.size(); }
  bool is_const(int id, double v) const { return node(id).op == Op::Const && node(id).value == v; }

 private:
  int intern(Node n);
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> index_;  // a node's identity (op, operands, value bits) -> id
};

// A double-like handle to a node, so that the dynamics read as they do over doubles.
struct Sym {
  ExprGraph* g = nullptr;
  int id = -1;
};
inline Sym operator+(Sym x, Sym y) {
  return {x.g, x.g->add(x.id, y.id)};
}
inline Sym operator-(Sym x, Sym y) {
  return {x.g, x.g->sub(x.id, y.id)};
}
inline Sym operator*(Sym x, Sym y) {
  return {x.g, x.g->mul(x.id, y.id)};
}
inline Sym operator/(Sym x, Sym y) {
  return {x.g, x.g->div(x.id, y.id)};
}
inline Sym operator-(Sym x) {
  return {x.g, x.g->neg(x.id)};
}
inline Sym& operator+=(Sym& x, Sym y) {
  return x = x + y;
}
inline Sym& operator-=(Sym& x, Sym y) {
  return x = x - y;
}
// What the robot kernels (robot/kernels/) ask of a scalar beyond arithmetic, found by argument-dependent
// lookup: trigonometry, constants, and a drive's Coulomb friction as one node (its sign test happens when
// the generated code runs).
inline Sym cos(Sym x) {
  return {x.g, x.g->cos(x.id)};
}
inline Sym sin(Sym x) {
  return {x.g, x.g->sin(x.id)};
}
inline Sym constant_like(Sym like, double v) {
  return {like.g, like.g->constant(v)};
}
inline void add_coulomb(Sym& t, Sym v, Sym pos, Sym neg) {
  t = t + Sym{t.g, t.g->coulomb(v.id, pos.id, neg.id)};
}

}  // namespace blocksim::codegen
