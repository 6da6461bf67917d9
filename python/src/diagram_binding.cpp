// Diagrams and runs: Diagram (load, blocks, parameters, validate, run, run_many) and Result (the run's
// scope logs handed to NumPy without a copy, final values, solver counts, CSV files). The loading, compiling
// and simulating are the library's own calls, the ones `blocksim run` makes (apps/cmd_run.cpp), and
// run_many runs on the tuner's thread pool (tuning/pso/thread_pool.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"
#include "python/src/diagram.hpp"
#include "python/src/errors.hpp"
#include "python/src/interrupt.hpp"
#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/scope_writer.hpp"
#include "scheduler/simulator.hpp"
#include "scheduler/solver.hpp"
#include "tuning/pso/thread_pool.hpp"

namespace py = pybind11;

namespace blocksim::python {

namespace {

void warn_all(const Diagram& d) {
  for (const auto& w : d.warnings())
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 2) != 0) throw py::error_already_set();
}

}  // namespace

SolverSpec solver_of(const Diagram& d, py::handle t_end, py::handle method, py::handle dt) {
  SolverSpec s = d.solver();
  const SourceLoc here{"<python>", 0, 0};
  if (!t_end.is_none()) s.t_end = to_number(t_end, "t_end"), s.locs["t_end"] = here;
  if (!dt.is_none()) s.dt = to_number(dt, "dt"), s.locs["dt"] = here;
  if (!method.is_none()) {
    if (!py::isinstance<py::str>(method)) throw py::type_error("solver must be a str (" + solver_names() + ")");
    const std::string m = method.cast<std::string>();
    require_solver(m, {"solver='" + m + "'", 0, 0});
    s.method = m;
  }
  return s;
}

std::shared_ptr<Result> run_once(const std::shared_ptr<const Diagram>& diagram, const ParameterSet& set,
                                 const SolverSpec& solver, const std::atomic<bool>* cancel) {
  using clock = std::chrono::steady_clock;
  auto r = std::make_shared<Result>();
  r->solver = solver;
  const auto t0 = clock::now();
  r->ctx = std::make_shared<Context>(diagram, set);
  RunOptions options;
  options.cancel = cancel;
  const auto t1 = clock::now();
  r->run = simulate(*r->ctx, r->solver, options);
  const auto t2 = clock::now();
  r->setup_time = std::chrono::duration<double>(t1 - t0).count();
  r->wall_time = std::chrono::duration<double>(t2 - t1).count();
  return r;
}

PyDiagram::PyDiagram(std::string path, ParameterSet base) : path_(std::move(path)), base_(std::move(base)) {
  {
    py::gil_scoped_release nogil;
    d_ = Diagram::load(path_, base_);
  }
  warn_all(*d_);
}

std::shared_ptr<Result> PyDiagram::run(py::handle set, py::handle t_end, py::handle method,
                                       py::handle dt) const {
  ParameterSet extra = to_parameter_set(set, "set");
  std::shared_ptr<const Diagram> d = d_;
  {
    py::gil_scoped_release nogil;
    if (!extra.empty()) {
      ParameterSet all = base_;
      all.append(extra);
      d = Diagram::load(path_, all);
    }
  }
  const SolverSpec solver = solver_of(*d, t_end, method, dt);
  const SigintWatch watch;
  std::shared_ptr<Result> r;
  {
    py::gil_scoped_release nogil;
    r = run_once(d, ParameterSet{}, solver, watch.flag());
  }
  watch.raise_if_interrupted();
  return r;
}

std::vector<std::shared_ptr<Result>> PyDiagram::run_many(py::handle sets, unsigned threads, py::handle t_end,
                                                         py::handle method, py::handle dt) const {
  if (py::isinstance<py::dict>(sets) || py::isinstance<py::str>(sets) || !py::isinstance<py::sequence>(sets))
    throw py::type_error("run_many takes a list of settings dicts, one per run");
  std::vector<ParameterSet> items;
  size_t i = 0;
  for (py::handle s : sets) {
    items.push_back(to_parameter_set(s, "settings[" + std::to_string(i++) + "]"));
    d_->check_targets(items.back());
  }
  const SolverSpec solver = solver_of(*d_, t_end, method, dt);
  std::vector<std::shared_ptr<Result>> out(items.size());
  const SigintWatch watch;
  {
    py::gil_scoped_release nogil;
    pso::ThreadPool pool(threads);
    pool.parallel_for(items.size(),
                      [&](std::size_t k, unsigned) { out[k] = run_once(d_, items[k], solver, watch.flag()); });
  }
  watch.raise_if_interrupted();
  return out;
}

namespace {

py::object value_to_python(const Value& v) {
  switch (v.kind) {
    case Value::Kind::String: return py::str(v.text);
    case Value::Kind::StringList: return py::cast(v.texts);
    case Value::Kind::Numbers: break;
  }
  const Eigen::MatrixXd& m = v.numbers;
  if (!v.is_matrix && m.size() == 1) return py::float_(m(0, 0));
  if (!v.is_matrix) return py::array_t<double>(m.size(), m.data());
  py::array_t<double> a({m.rows(), m.cols()});
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) a.mutable_at(r, c) = m(r, c);
  return a;
}

py::dict solver_dict(const SolverSpec& s) {
  py::dict d;
  d["method"] = s.method, d["t_end"] = s.t_end, d["dt"] = s.dt, d["log_dt"] = s.log_dt > 0 ? s.log_dt : s.dt;
  d["rtol"] = s.rtol, d["atol"] = s.atol, d["max_step"] = s.max_step;
  return d;
}

// The log of scope `k` as a read-only rows x (1 + width) view of its buffer; the array keeps the run's
// Context alive (a capsule holding a reference), so nothing is copied.
py::array log_view(const std::shared_ptr<Result>& r, size_t k) {
  const ScopeLog& log = r->ctx->logs()[k];
  const auto cols = static_cast<py::ssize_t>(log.width + 1);
  const auto rows = static_cast<py::ssize_t>(log.rows());
  auto* keep = new std::shared_ptr<Context>(r->ctx);
  py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<Context>*>(p); });
  static const double kEmpty = 0;
  const double* data = log.data.empty() ? &kEmpty : log.data.data();
  py::array a(py::dtype::of<double>(), {rows, cols},
              {cols * static_cast<py::ssize_t>(sizeof(double)), static_cast<py::ssize_t>(sizeof(double))}, data,
              owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::dict stats_dict(const SolverStats& s) {
  py::dict d;
  d["steps"] = s.steps, d["error_test_failures"] = s.rejected, d["evaluations"] = s.evaluations;
  d["jacobians"] = s.jacobians, d["dq_evaluations"] = s.dq_evaluations;
  d["nonlinear_iterations"] = s.nonlinear_iterations, d["nonlinear_failures"] = s.nonlinear_failures;
  d["zero_crossing_evaluations"] = s.zero_crossing_evaluations, d["events"] = s.events;
  d["solve_seconds"] = s.solve_seconds;
  d["jacobian"] = s.jacobian.empty() ? std::string("none") : s.jacobian;
  if (!s.jacobian_note.empty()) d["jacobian_note"] = s.jacobian_note;
  return d;
}

// A failed run raises RunError carrying the Result (its scopes hold the rows up to the failure).
void raise_if_failed(const std::shared_ptr<Result>& r) {
  if (!r->run.ok) raise_run_error(r->run.message, r->run.block, r->run.t, py::cast(r));
}

}  // namespace

void bind_diagram(py::module_& m) {
  py::class_<Result, std::shared_ptr<Result>>(m, "_Result")
      .def_property_readonly("ok", [](const Result& r) { return r.run.ok; })
      .def_property_readonly("message", [](const Result& r) { return r.run.message; })
      .def_property_readonly("failed_block", [](const Result& r) { return r.run.block; })
      .def_property_readonly("t", [](const Result& r) { return r.run.t; })
      .def_property_readonly("wall_time", [](const Result& r) { return r.wall_time; })
      .def_property_readonly("setup_time", [](const Result& r) { return r.setup_time; })
      .def_property_readonly("stats", [](const Result& r) { return stats_dict(r.run.stats); })
      .def_property_readonly("solver", [](const Result& r) { return solver_dict(r.solver); })
      .def("_logs",
           [](const std::shared_ptr<Result>& r) {
             py::list out;
             const auto& logs = r->ctx->logs();
             for (size_t k = 0; k < logs.size(); ++k) {
               if (!logs[k].enabled) continue;
               out.append(py::make_tuple(logs[k].file, r->ctx->diagram().block(logs[k].block).name,
                                         logs[k].labels, log_view(r, k)));
             }
             return out;
           })
      .def(
          "_to_csv",
          [](const Result& r, const std::string& dir) {
            std::vector<std::string> paths;
            for (const auto& w : write_scopes(*r.ctx, dir, r.run.ok)) paths.push_back(w.path);
            return paths;
          },
          py::arg("dir"));

  py::class_<PyDiagram>(m, "_Diagram")
      .def(py::init([](const std::string& path, py::handle set) {
             return std::make_unique<PyDiagram>(path, to_parameter_set(set, "set"));
           }),
           py::arg("path"), py::arg("set") = py::none())
      .def_property_readonly("name", [](const PyDiagram& d) { return d.diagram().name(); })
      .def_property_readonly("file", [](const PyDiagram& d) { return d.path(); })
      .def_property_readonly("solver", [](const PyDiagram& d) { return solver_dict(d.diagram().solver()); })
      .def_property_readonly("blocks",
                             [](const PyDiagram& d) {
                               py::list out;
                               const Diagram& g = d.diagram();
                               for (int b = 0; b < g.num_blocks(); ++b) {
                                 const auto k = static_cast<size_t>(b);
                                 py::dict e;
                                 e["name"] = g.block(k).name, e["type"] = g.block(k).info->type;
                                 e["inputs"] = g.input_names(k), e["outputs"] = g.output_names(k);
                                 e["input_widths"] = g.input_widths(k), e["output_widths"] = g.output_widths(k);
                                 out.append(e);
                               }
                               return out;
                             })
      .def_property_readonly("parameters",
                             [](const PyDiagram& d) {
                               py::dict out;
                               for (const auto& [name, v] : d.diagram().top_parameters())
                                 out[py::str(name)] = value_to_python(v);
                               return out;
                             })
      .def("validate",
           [](const PyDiagram& d) {
             check_solver(d.diagram(), d.diagram().solver());
             return d.diagram().warnings();
           })
      .def(
          "run",
          [](const PyDiagram& d, py::handle set, py::handle t_end, py::handle solver, py::handle dt) {
            auto r = d.run(set, t_end, solver, dt);
            raise_if_failed(r);
            return r;
          },
          py::arg("set") = py::none(), py::arg("t_end") = py::none(), py::arg("solver") = py::none(),
          py::arg("dt") = py::none())
      .def(
          "run_many",
          [](const PyDiagram& d, py::handle sets, unsigned threads, py::handle t_end, py::handle solver,
             py::handle dt, bool raise_on_failure) {
            auto rs = d.run_many(sets, threads, t_end, solver, dt);
            if (raise_on_failure)
              for (const auto& r : rs) raise_if_failed(r);
            return rs;
          },
          py::arg("settings"), py::arg("threads") = 0u, py::arg("t_end") = py::none(),
          py::arg("solver") = py::none(), py::arg("dt") = py::none(), py::arg("raise_on_failure") = true);
}

}  // namespace blocksim::python
