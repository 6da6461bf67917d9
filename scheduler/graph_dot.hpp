#pragma once
// Graphviz DOT of a compiled diagram, drawn the way a Simulink user reads a block diagram:
// - each block is a box (an HTML-like table) titled with its name and type (and its sample time), with one
//   slot per input port on the left and one per output port on the right, named as the block declares them;
// - each signal is an edge from output slot to input slot, labelled with its width only where it is > 1;
// - signals run left to right; an edge that closes a loop (a back edge of a depth-first walk from the blocks
//   without inputs) is laid out reversed, so that it is routed back underneath instead of bending the ranks;
// - subsystems are dashed, labelled clusters; block kinds are coloured (sources, sinks, control, robot);
//   the sinks of the top level (scopes) stand in the last column.
#include <string>

#include "scheduler/diagram.hpp"

namespace blocksim {
std::string to_dot(const Diagram& d);
}
