#pragma once
// Column headers of scope files carry an optional unit: `tau1[Nm]` or `q1 (rad)`. The plot command puts the
// unit on the axis and the metrics command pairs a column with its reference `<name>_ref` by the bare name.
#include <string>
#include <string_view>

namespace blocksim {

struct ColumnName {
  std::string name;  // the header without its unit, trimmed ("tau1")
  std::string unit;  // "" when the header has none ("Nm")
};

// Splits a trailing `[unit]` or ` (unit)` off a header. A bracket holding only digits is a vector index, not
// a unit (the scope writes `block.port[2]` for unlabelled vector components), so `u[2]` keeps its name.
ColumnName split_unit(std::string_view header);

// The reference column's bare name for a data column: "q1[rad]" -> "q1_ref".
std::string reference_name_for(std::string_view header);

}  // namespace blocksim
