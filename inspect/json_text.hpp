#pragma once
// The pieces of the page's embedded JSON: strings escaped for JSON inside an HTML <script> element (so "</"
// is written "<\/"), numbers, and arrays of numbers as base64 of their little-endian bytes (a quarter to a
// half the size of decimal text, and decoded by the page with atob into typed arrays).
#include <span>
#include <string>
#include <string_view>

namespace blocksim::inspect {

// "text" with its quotes.
std::string json_string(std::string_view text);

// The shortest decimal that reads back as v; null for NaN and infinities (JSON has neither).
std::string json_number(double v);

// Base64 (RFC 4648, padded) of the bytes.
std::string base64(std::span<const unsigned char> bytes);

// As float64 (times: exact) and float32 (values: 7 significant digits, half the size).
std::string base64_f64(std::span<const double> v);
std::string base64_f32(std::span<const double> v);

}  // namespace blocksim::inspect
