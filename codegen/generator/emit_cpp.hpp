#pragma once
// Prints the part of an expression graph that some outputs need as the body of a C++ function: one
// `const double tN = ...;` per operation, in an order that interleaves long dependency chains with
// independent work (list scheduling, see emit_cpp.cpp), constants as round-trip literals, model fields and
// arguments by name.
#include <ostream>
#include <string>
#include <vector>

#include "codegen/generator/expr_graph.hpp"

namespace blocksim::codegen {

struct Assignment {
  std::string target;  // "tau[2]"
  Sym value;
};

// The statements of a function body. With `positive`, the body then returns whether each of those values is
// > 0 and finite (the assignments are made either way).
void emit_body(std::ostream& os, const ExprGraph& g, const std::vector<Assignment>& assignments,
               const std::vector<Sym>& positive = {});

// A double as a C++ literal that reads back to the same bits.
std::string literal(double v);

}  // namespace blocksim::codegen
