#include "util/column_name.hpp"

#include <algorithm>
#include <cctype>

namespace blocksim {

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool all_digits(std::string_view s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}
}  // namespace

ColumnName split_unit(std::string_view header) {
  const std::string_view h = trim(header);
  if (h.size() >= 2) {
    const char close = h.back();
    const char open = close == ']' ? '[' : close == ')' ? '(' : '\0';
    if (open != '\0') {
      const size_t at = h.rfind(open);
      if (at != std::string_view::npos && at > 0) {
        const std::string_view unit = trim(h.substr(at + 1, h.size() - at - 2));
        const std::string_view name = trim(h.substr(0, at));
        if (!unit.empty() && !name.empty() && !all_digits(unit))
          return {std::string(name), std::string(unit)};
      }
    }
  }
  return {std::string(h), ""};
}

std::string reference_name_for(std::string_view header) {
  return split_unit(header).name + "_ref";
}

}  // namespace blocksim
