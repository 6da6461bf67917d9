#include "python/src/errors.hpp"

#include <Python.h>

#include "python/src/bindings.hpp"

namespace py = pybind11;

namespace blocksim::python {

namespace {

// Created once at import and never freed (module-lifetime objects, as pybind11's own exceptions are).
PyObject* g_input_error = nullptr;
PyObject* g_run_error = nullptr;

}  // namespace

py::object input_error_object(const InputError& e) {
  py::object exc = py::reinterpret_steal<py::object>(
      PyObject_CallFunction(g_input_error, "s", e.formatted().c_str()));
  if (!exc) throw py::error_already_set();
  exc.attr("file") = e.loc().file;
  exc.attr("line") = e.loc().line;
  exc.attr("column") = e.loc().col;
  exc.attr("message") = std::string(e.what());
  py::list notes;
  for (const auto& n : e.notes()) notes.append(n);
  exc.attr("notes") = notes;
  return exc;
}

void raise_run_error(const std::string& message, const std::string& block, double time, py::object result) {
  py::object exc =
      py::reinterpret_steal<py::object>(PyObject_CallFunction(g_run_error, "s", message.c_str()));
  if (!exc) throw py::error_already_set();
  exc.attr("block") = block.empty() ? py::object(py::none()) : py::object(py::str(block));
  exc.attr("time") = time;
  exc.attr("result") = std::move(result);
  PyErr_SetObject(g_run_error, exc.ptr());
  throw py::error_already_set();
}

void bind_errors(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "blocksim.InputError",
      "Bad input (a diagram, spec or robot file, a parameter, an argument): str(e) is what the command line\n"
      "prints, FILE:LINE:COL: error: MESSAGE with its note lines; e.file, e.line, e.column (0 when\n"
      "unknown), e.message and e.notes (a list) are its parts.",
      PyExc_ValueError, nullptr);
  g_run_error = PyErr_NewExceptionWithDoc(
      "blocksim.RunError",
      "A simulation that failed (NaN/Inf, a solver failure, a wall-time budget): e.block names the block\n"
      "that failed (None when none did), e.time is the time reached, e.result the partial Result.",
      PyExc_RuntimeError, nullptr);
  m.add_object("InputError", py::handle(g_input_error));
  m.add_object("RunError", py::handle(g_run_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object exc = input_error_object(e);
      PyErr_SetObject(g_input_error, exc.ptr());
    }
  });
}

}  // namespace blocksim::python
