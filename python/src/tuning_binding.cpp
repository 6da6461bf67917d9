// Tuning, sweeps and studies: the same library calls `blocksim tune`, `blocksim sweep` and `blocksim study`
// make (tuning/tuner.hpp, sweep.hpp, study_run.hpp), with the GIL released; their summaries and progress,
// which the command line prints, are handed back as text. The package layer reads the files they write
// (convergence.csv, sweep.csv) into arrays. A progress callback and Ctrl-C stop them through the tuner's own
// hooks (after an iteration or a chunk of rows), so what they write stays consistent (a tune's checkpoint).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "python/src/bindings.hpp"
#include "python/src/interrupt.hpp"
#include "python/src/progress.hpp"
#include "tuning/study_run.hpp"
#include "tuning/sweep.hpp"
#include "tuning/tuner.hpp"

namespace py = pybind11;

namespace blocksim::python {

namespace {

// fn(stop) with the GIL released, where `stop` turns true on Ctrl-C; then the exception the progress
// callback raised, if it did, else KeyboardInterrupt after a Ctrl-C, else fn's outcome.
template <class Fn>
auto run_watched(ProgressCallback& report, Fn fn) {
  const SigintWatch watch;
  auto outcome = [&] {
    py::gil_scoped_release nogil;
    return fn(watch.flag());
  }();
  report.raise_if_failed();
  watch.raise_if_interrupted();
  return outcome;
}

}  // namespace

void bind_tuning(py::module_& m) {
  m.def(
      "_tune",
      [](const std::string& spec, const std::string& out, unsigned threads, std::optional<std::uint64_t> seed,
         std::optional<std::size_t> iterations, std::optional<std::size_t> particles, bool plot,
         py::object progress) {
        tuning::TuneArgs a;
        a.spec = spec, a.out = out, a.threads = threads, a.seed = seed;
        a.iterations = iterations, a.particles = particles, a.plot = plot;
        ProgressCallback report(std::move(progress));
        a.after_iteration = [&report](const pso::Swarm& s) { return report(s); };
        std::ostringstream text, log;
        const tuning::TuneOutcome oc = run_watched(report, [&](const std::atomic<bool>* stop) {
          a.stop = stop;
          return tuning::run_tune(a, text, log);
        });
        py::dict d;
        d["names"] = oc.names, d["best"] = oc.result.best_position, d["objective"] = oc.result.best_value;
        d["iterations"] = oc.result.iterations, d["evaluations"] = oc.result.evaluations;
        d["failures"] = oc.result.failures, d["out_dir"] = oc.out_dir, d["summary"] = text.str();
        d["log"] = log.str(), d["interrupted"] = oc.interrupted;
        return d;
      },
      py::arg("spec"), py::arg("out"), py::arg("threads"), py::arg("seed"), py::arg("iterations"),
      py::arg("particles"), py::arg("plot"), py::arg("progress"));
  m.def(
      "_sweep",
      [](const std::string& spec, const std::string& out, unsigned threads, const std::vector<std::string>& sets,
         py::object progress) {
        tuning::SweepArgs a;
        a.spec = spec, a.out = out, a.threads = threads, a.sets = sets, a.quiet = true;
        ProgressCallback report(std::move(progress));
        a.after_chunk = [&report](std::size_t done, std::size_t total, double best, std::size_t failed) {
          return report(done, total, best, failed);
        };
        std::ostringstream text, log;
        const tuning::SweepOutcome oc = run_watched(report, [&](const std::atomic<bool>* stop) {
          a.stop = stop;
          return tuning::run_sweep(a, text, log);
        });
        py::dict d;
        d["runs"] = oc.runs, d["failed"] = oc.failed, d["undefined"] = oc.undefined, d["csv"] = oc.csv;
        d["interrupted"] = oc.interrupted;
        d["summary"] = text.str(), d["log"] = log.str();
        return d;
      },
      py::arg("spec"), py::arg("out"), py::arg("threads"), py::arg("sets"), py::arg("progress"));
  m.def(
      "_study",
      [](const std::string& study, const std::string& out, unsigned threads, bool quick,
         const std::vector<std::string>& only, bool figures) {
        tuning::StudyArgs a;
        a.study = study, a.out = out, a.threads = threads, a.quick = quick, a.only = only;
        a.figures = figures, a.quiet = true;
        std::ostringstream text, log;
        tuning::StudyOutcome oc;
        {
          py::gil_scoped_release nogil;
          oc = tuning::run_study(a, text, log);
        }
        py::dict d;
        d["out_dir"] = oc.out_dir, d["warnings"] = oc.warnings, d["summary"] = text.str(), d["log"] = log.str();
        return d;
      },
      py::arg("study"), py::arg("out"), py::arg("threads"), py::arg("quick"), py::arg("only"),
      py::arg("figures"));
}

}  // namespace blocksim::python
