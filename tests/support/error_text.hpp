#pragma once
// What an input error says, for the tests of error messages.
#include <string>

#include "util/input_error.hpp"

namespace blocksim::testing {

// The InputError that f() throws, formatted as the program prints it ("FILE:LINE:COL: error: …" and its
// notes), or "" when it throws none: EXPECT_EQ(error_text([&] { load_spec(path); }), "s.yaml:2:3: …").
template <class F>
std::string error_text(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "";
}

}  // namespace blocksim::testing
