#pragma once
// Python values in: parameter settings (dict of target -> number, list, array or expression string) and
// arrays of joint values, each checked with a message that names the argument, so that a wrong type, shape
// or a NaN is a TypeError or ValueError rather than a crash or a silent conversion.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "scheduler/parameter_set.hpp"

namespace blocksim::python {

// `set` is None or a dict {target: value}; `where` names it in messages ("set"). Values: int or float (a
// number), a list or array of numbers (a vector; nested: a matrix), or a str (an expression, as --set
// reads it: "1/$m"). Each assignment's location is `where['target']`.
ParameterSet to_parameter_set(pybind11::handle set, const std::string& where);

// A float64 C-contiguous copy (or view) of `obj` whose last dimension is `n` and whose number of
// dimensions is 1 or 2 (N rows: a batch); every entry finite. `name` starts the messages.
pybind11::array_t<double> joint_array(pybind11::handle obj, const char* name, int n);
// joint_array without the test of the entries' finiteness, for a batch that tests each row as it reads it
// (all_finite) rather than in a pass of its own over the data, and then calls require_finite for the
// message; a NaN still comes before a wrong shape, as in joint_array.
pybind11::array_t<double> joint_array_unchecked(pybind11::handle obj, const char* name, int n);

// A float64 C-contiguous array of real numbers of any shape, every entry finite (the caller checks the
// shape): a TypeError for str, None or a non-numeric dtype, a ValueError for ragged lists, NaN or Inf.
pybind11::array_t<double> float_array(pybind11::handle obj, const char* name);

// The ValueError of float_array for the first entry of `a` that is NaN or an infinity ("NAME holds NaN
// (flat index I)"); returns when there is none.
void require_finite(const pybind11::array_t<double>& a, const char* name);

// True when no p[i], i < n, is NaN or an infinity. Both have every exponent bit set, and only then does
// adding one to the exponent field carry into the sign bit: an and, an add and an or per entry, which the
// compiler vectorises with plain SSE2 (a 64-bit equality test needs SSE4.1, so it stayed scalar; and
// std::isfinite in a loop that may stop early is not vectorised at all).
inline bool all_finite(const double* p, std::size_t n) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL, kExponentOne = 0x0010000000000000ULL;
  std::uint64_t any = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, p + i, sizeof bits);
    any |= (bits & kExponent) + kExponentOne;
  }
  return (any >> 63) == 0;
}

// A finite float from an int or float (not a bool, not a str): TypeError/ValueError otherwise.
double to_number(pybind11::handle obj, const char* name);

}  // namespace blocksim::python
