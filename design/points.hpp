#pragma once
// The points a linearisation names on the command line: `block.port` or `block.port[i]`, an output port of
// a block (a signal), with its element; and the checks that they make sense (the output reachable from an
// input, the opening inside a loop), each an InputError naming what to change.
#include <string>
#include <vector>

#include "scheduler/diagram.hpp"

namespace blocksim::design {

struct SignalPoint {
  OutputRef port;
  int element = -1;  // -1: every element of the port
  std::string text;  // as written
};

// Parses and resolves `text` against the diagram (unknown block or port, an input port, an element out of
// range: InputError at `where`, "--in" say).
SignalPoint parse_point(const Diagram& d, const std::string& text, const std::string& where);

// The names of the elements a point selects: "block.port" for a scalar, "block.port[i]" otherwise.
std::vector<std::string> element_names(const Diagram& d, const SignalPoint& p);
std::vector<int> elements(const Diagram& d, const SignalPoint& p);

// Whether `to`'s value can change with the signal at `from` (through any block, its states included), with
// the signals in `held` cut (they keep their value whatever drives them).
bool reaches(const Diagram& d, const OutputRef& from, const OutputRef& to, const std::vector<OutputRef>& held);
// Whether the signal at `p` feeds back on itself.
bool in_loop(const Diagram& d, const OutputRef& p);

}  // namespace blocksim::design
