#pragma once
// blocksim.InputError (a ValueError with file, line, column, message, notes: what the CLI prints as
// FILE:LINE:COL: error: ...) and blocksim.RunError (a RuntimeError with block and time). C++ InputErrors
// become the former wherever they are thrown; a failed run is raised by the run's binding.
#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "util/input_error.hpp"

namespace blocksim::python {

// Raises blocksim.RunError(message) with .block, .time and .result (the partial result, or None).
[[noreturn]] void raise_run_error(const std::string& message, const std::string& block, double time,
                                  pybind11::object result);

// A Python exception caught where it cannot propagate (inside a hook of the tuner, between a batch's runs),
// kept to be raised once the C++ caller has stopped cleanly.
class DeferredError {
 public:
  void keep(pybind11::error_already_set&& e) { error_.emplace(std::move(e)); }
  bool kept() const { return error_.has_value(); }
  // With the GIL held: raises the kept exception (once), if any.
  void raise_if_kept() {
    if (!error_) return;
    pybind11::error_already_set e = std::move(*error_);
    error_.reset();
    throw e;
  }

 private:
  std::optional<pybind11::error_already_set> error_;
};

// The Python exception object for an InputError (not raised), for callers that attach it elsewhere.
pybind11::object input_error_object(const InputError& e);

}  // namespace blocksim::python
