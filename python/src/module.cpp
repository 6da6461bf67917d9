// The extension module _blocksim: a thin binding over the libraries (scheduler, tuning, robot); every
// computation is theirs. The package layer (python/blocksim/) adds the Python-side conveniences.
#include "python/src/bindings.hpp"
#include "python/src/interrupt.hpp"

PYBIND11_MODULE(_blocksim, m) {
  m.doc() = "blocksim's C++ core (use the package blocksim, which wraps this module)";
  blocksim::python::bind_errors(m);
  blocksim::python::bind_diagram(m);
  blocksim::python::bind_robot(m);
  blocksim::python::bind_tuning(m);
  blocksim::python::bind_objective(m);
  blocksim::python::remember_main_thread();
}
