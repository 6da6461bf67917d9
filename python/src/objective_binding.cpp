// blocksim.tune(diagram, params=..., objective=fn): the tuner's swarm (tuning/pso: Swarm, run, Options,
// ThreadPool) over a Python objective. Each iteration's simulations run on the pool without the GIL, as the
// built-in objectives' do; then, with the GIL, the objective is called on each finished run in particle
// order, one at a time, so the swarm sees the same values in the same order as with a built-in objective
// of the same quantity, and moves the same. A failed run costs the penalty without calling fn (as in the
// tuner); an exception of fn (or of the package's check of its value) stops the swarm after that iteration
// and is raised.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "python/src/bindings.hpp"
#include "python/src/convert.hpp"
#include "python/src/diagram.hpp"
#include "python/src/errors.hpp"
#include "python/src/interrupt.hpp"
#include "python/src/progress.hpp"
#include "tuning/output.hpp"
#include "tuning/pso/run.hpp"
#include "tuning/pso/thread_pool.hpp"

namespace py = pybind11;

namespace blocksim::python {

namespace {

class PythonObjective final : public pso::Evaluator {
 public:
  PythonObjective(std::shared_ptr<const Diagram> diagram, ParameterSet fixed, SolverSpec solver,
                  std::vector<std::string> names, py::object call, unsigned threads,
                  const std::atomic<bool>* cancel)
      : diagram_(std::move(diagram)),
        fixed_(std::move(fixed)),
        solver_(std::move(solver)),
        names_(std::move(names)),
        call_(std::move(call)),
        pool_(threads),
        cancel_(cancel) {}

  unsigned threads() const { return pool_.size(); }
  bool failed() const { return error_.kept(); }

  // The assignments of a point: the fixed settings, then the tunables (the tuner's order of the two).
  ParameterSet set_of(std::span<const double> x) const {
    ParameterSet set = fixed_;
    for (std::size_t d = 0; d < names_.size(); ++d) set.set(names_[d], x[d]);
    return set;
  }

  // Called by the swarm without the GIL.
  void evaluate(const pso::Problem& problem, std::span<const double> points,
                std::span<pso::Evaluation> out) override {
    const std::size_t dim = problem.dimension(), n = out.size();
    std::vector<std::shared_ptr<Result>> runs(n);
    std::vector<std::string> errors(n);
    pool_.parallel_for(n, [&](std::size_t i, unsigned) {
      try {
        runs[i] = run_once(diagram_, set_of(points.subspan(i * dim, dim)), solver_, cancel_);
      } catch (const std::exception& e) {  // a parameter value a block refuses
        errors[i] = e.what();
      }
    });
    py::gil_scoped_acquire gil;
    for (std::size_t i = 0; i < n; ++i) {
      pso::Evaluation& e = out[i];
      e.failed = true;
      if (error_.kept() || (cancel_ && cancel_->load())) {
        e.error = "not evaluated: the tuning stops";
      } else if (!errors[i].empty()) {
        e.error = errors[i];
      } else if (!runs[i]->run.ok) {
        e.error = runs[i]->run.message;
      } else {
        try {
          py::dict point;
          for (std::size_t d = 0; d < dim; ++d) point[py::str(names_[d])] = points[i * dim + d];
          e.value = call_(py::cast(runs[i]), point).cast<double>();
          e.failed = false;
        } catch (py::error_already_set& ex) {
          error_.keep(std::move(ex));
          e.error = "the objective raised";
        }
      }
    }
  }

  // With the GIL held: raises what the objective raised.
  void raise_if_failed() { error_.raise_if_kept(); }

 private:
  std::shared_ptr<const Diagram> diagram_;
  ParameterSet fixed_;
  SolverSpec solver_;
  std::vector<std::string> names_;
  py::object call_;
  pso::ThreadPool pool_;
  const std::atomic<bool>* cancel_;
  DeferredError error_;
};

py::dict history_dict(const std::vector<pso::IterationRecord>& h) {
  std::vector<double> iteration, best, mean, worst, evaluations, failures, seconds;
  for (const auto& r : h) {
    iteration.push_back(static_cast<double>(r.iteration)), best.push_back(r.best), mean.push_back(r.mean);
    worst.push_back(r.worst), evaluations.push_back(static_cast<double>(r.evaluations));
    failures.push_back(static_cast<double>(r.failures)), seconds.push_back(r.seconds);
  }
  py::dict d;
  d["iteration"] = iteration, d["best"] = best, d["mean"] = mean, d["worst"] = worst;
  d["evaluations"] = evaluations, d["failures"] = failures, d["seconds"] = seconds;
  return d;
}

}  // namespace

void bind_objective(py::module_& m) {
  m.def(
      "_tune_objective",
      [](const PyDiagram& d, const std::vector<std::string>& names, const std::vector<double>& lower,
         const std::vector<double>& upper, const std::vector<bool>& log_scale, py::handle set,
         py::object call, py::object progress, unsigned threads, std::uint64_t seed, std::size_t iterations,
         std::size_t particles, double penalty, py::handle t_end, py::handle method, py::handle dt,
         const std::string& out) {
        pso::Problem problem;
        problem.lower = lower, problem.upper = upper, problem.log_scale = log_scale, problem.names = names;
        problem.identity = "python objective over " + d.path();
        problem.objective = [](std::span<const double>) -> double {
          throw std::logic_error("a Python objective is evaluated in batches, by PythonObjective");
        };
        pso::Options options = pso::Options::defaults(pso::Variant::inertia);
        options.seed = seed, options.iterations = iterations, options.particles = particles;
        options.penalty = penalty;
        try {
          pso::validate(problem);
          pso::validate(options);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(e.what());
        }
        const SolverSpec solver = solver_of(d.diagram(), t_end, method, dt);
        check_solver(d.diagram(), solver);
        ParameterSet fixed = to_parameter_set(set, "set");
        d.diagram().check_targets(fixed);
        ProgressCallback report(std::move(progress));
        const SigintWatch watch;
        PythonObjective ev(d.compiled(), std::move(fixed), solver, names, std::move(call), threads,
                           watch.flag());
        {
          // Every name must exist and the diagram must accept a point (the middle of the box) before the
          // swarm starts: InputError with "did you mean", as the tuner's spec check gives.
          std::vector<double> mid(names.size());
          for (std::size_t k = 0; k < names.size(); ++k)
            mid[k] = problem.is_log(k) ? std::sqrt(lower[k] * upper[k]) : 0.5 * (lower[k] + upper[k]);
          const ParameterSet trial = ev.set_of(mid);
          d.diagram().check_targets(trial);
          py::gil_scoped_release nogil;
          const Context probe(d.compiled(), trial);
        }
        pso::Swarm swarm(problem, options);
        pso::RunResult r;
        {
          py::gil_scoped_release nogil;
          r = pso::run(swarm, ev, [&](const pso::Swarm& s) {
            if (ev.failed() || watch.fired()) return false;
            return report(s);
          });
        }
        if (!out.empty()) {
          namespace fs = std::filesystem;
          fs::create_directories(out);
          tuning::write_file_atomic((fs::path(out) / "convergence.csv").string(),
                                    tuning::convergence_csv(swarm.state().history));
          tuning::write_file_atomic(
              (fs::path(out) / "best.yaml").string(),
              tuning::best_yaml(
                  {"blocksim.tune of " + d.path() + " with a Python objective: best of " +
                       std::to_string(r.evaluations) + " evaluations (seed " + std::to_string(seed) + ")",
                   "use: blocksim run " + d.path() + " --params best.yaml"},
                  names, r.best_position));
        }
        // Raised once the files are written, as the tuner writes its own before it stops.
        ev.raise_if_failed();
        watch.raise_if_interrupted();
        report.raise_if_failed();
        py::dict res;
        res["names"] = names, res["best"] = r.best_position, res["objective"] = r.best_value;
        res["iterations"] = r.iterations, res["evaluations"] = r.evaluations, res["failures"] = r.failures;
        res["interrupted"] = r.interrupted, res["history"] = history_dict(swarm.state().history);
        res["out_dir"] = out.empty() ? py::object(py::none()) : py::object(py::str(out));
        res["threads"] = ev.threads();
        return res;
      },
      py::arg("diagram"), py::arg("names"), py::arg("lower"), py::arg("upper"), py::arg("log_scale"),
      py::arg("set"), py::arg("call"), py::arg("progress"), py::arg("threads"), py::arg("seed"),
      py::arg("iterations"), py::arg("particles"), py::arg("penalty"), py::arg("t_end"), py::arg("solver"),
      py::arg("dt"), py::arg("out"));
}

}  // namespace blocksim::python
