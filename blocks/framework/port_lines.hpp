#pragma once
// The port list of `blocksim blocks TYPE`, made from the ports a block declares (add_input, add_output) and
// the PortDoc given there, so the catalogue cannot name a port the block does not have.
#include <string>
#include <vector>

#include "blocks/framework/block.hpp"

namespace blocksim {

struct PortLine {
  std::string name;   // "u", or "u1…un" for numbered ports
  std::string width;  // PortDoc::width, else "inherited" or the fixed width
  std::string what;
};

// One line per port, in declaration order, except that numbered ports stem1, stem2, …, stemK (K >= 2, each
// with the same width text and doc) become one line "stem1…stemn": their count is a parameter.
std::vector<PortLine> port_lines(const std::vector<InputPort>& ports);
std::vector<PortLine> port_lines(const std::vector<OutputPort>& ports);

}  // namespace blocksim
