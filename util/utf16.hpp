#pragma once
// UTF-8 text to UTF-16 code units and back: MATLAB keeps the text of its char arrays as UTF-16 code units (the
// MAT-file's scope labels, README "Scopes"). A character outside the Basic Multilingual Plane takes a surrogate
// pair. Bytes that are not UTF-8, and unpaired surrogates, become U+FFFD.
#include <cstdint>
#include <string>
#include <string_view>

namespace blocksim {

std::u16string utf8_to_utf16(std::string_view text);
std::string utf16_to_utf8(std::u16string_view units);

}  // namespace blocksim
