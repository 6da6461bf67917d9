#pragma once
// A string in double quotes with only the quote and the backslash escaped: what a YAML double-quoted
// scalar (Value::to_yaml) and a DOT quoted ID (graph_dot) both read back as the text itself.
#include <string>

namespace blocksim {
std::string quoted(const std::string& s);
}  // namespace blocksim
