#pragma once
// blocksim.InputError (a ValueError with file, line, column, message, notes: what the CLI prints as
// FILE:LINE:COL: error: ...) and blocksim.RunError (a RuntimeError with block and time). C++ InputErrors
// become the former wherever they are thrown; a failed run is raised by the run's binding.
#include <pybind11/pybind11.h>

#include <string>

#include "util/input_error.hpp"

namespace blocksim::python {

// Raises blocksim.RunError(message) with .block, .time and .result (the partial result, or None).
[[noreturn]] void raise_run_error(const std::string& message, const std::string& block, double time,
                                  pybind11::object result);

// The Python exception object for an InputError (not raised), for callers that attach it elsewhere.
pybind11::object input_error_object(const InputError& e);

}  // namespace blocksim::python
