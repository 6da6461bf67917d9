#pragma once
// Numbers in shortest round-trip form (what the CSV and every command print).
#include <string>

namespace blocksim {
std::string format_number(double v);
// Appends to `out` without allocating when `out` has capacity (used by the CSV writer).
void append_number(std::string& out, double v);
}  // namespace blocksim
