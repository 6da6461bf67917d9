#pragma once
// The pieces of the extension module _blocksim, one file each: errors, conversions, diagrams and runs, robots,
// tuning, tuning over a Python objective. The package blocksim (python/blocksim/__init__.py) re-exports them
// with a pure-Python layer.
#include <pybind11/pybind11.h>

namespace blocksim::python {

void bind_errors(pybind11::module_& m);
void bind_diagram(pybind11::module_& m);
void bind_robot(pybind11::module_& m);
void bind_tuning(pybind11::module_& m);
void bind_objective(pybind11::module_& m);

}  // namespace blocksim::python
