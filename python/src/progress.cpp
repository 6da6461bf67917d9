#include "python/src/progress.hpp"

#include <cmath>

namespace py = pybind11;

namespace blocksim::python {

ProgressCallback::ProgressCallback(py::object callback) : callback_(std::move(callback)) {
  if (!callback_.is_none() && !PyCallable_Check(callback_.ptr()))
    throw py::type_error("progress must be callable (or None), got " +
                         py::repr(callback_).cast<std::string>());
}

ProgressCallback::~ProgressCallback() = default;

bool ProgressCallback::call(py::object iteration, py::object best, py::dict info) {
  try {
    const py::object r = callback_(std::move(iteration), std::move(best), std::move(info));
    if (r.is(py::bool_(false))) stopped_ = true;
  } catch (py::error_already_set& e) {
    error_.keep(std::move(e));
  }
  return !stopped_ && !error_.kept();
}

bool ProgressCallback::operator()(const pso::Swarm& swarm) {
  if (callback_.is_none()) return true;
  py::gil_scoped_acquire gil;
  const pso::IterationRecord& h = swarm.state().history.back();
  py::dict info, position;
  const std::vector<double> best = swarm.best_position();
  for (std::size_t d = 0; d < best.size(); ++d) position[py::str(swarm.problem().name(d))] = best[d];
  info["iterations"] = swarm.options().iterations, info["swarm_best"] = h.swarm_best, info["mean"] = h.mean;
  info["worst"] = h.worst, info["evaluations"] = h.evaluations, info["failures"] = h.failures;
  info["seconds"] = h.seconds, info["best_position"] = position;
  return call(py::int_(h.iteration), py::float_(h.best), info);
}

bool ProgressCallback::operator()(std::size_t done, std::size_t total, double best, std::size_t failed) {
  if (callback_.is_none()) return true;
  py::gil_scoped_acquire gil;
  py::dict info;
  info["runs"] = total, info["failed"] = failed;
  return call(py::int_(done), std::isfinite(best) ? py::object(py::float_(best)) : py::object(py::none()),
              info);
}

}  // namespace blocksim::python
