#include "tuning/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>

#include "tuning/cluster.hpp"
#include "tuning/evaluator.hpp"
#include "tuning/output.hpp"
#include "tuning/progress.hpp"
#include "tuning/pso/rng.hpp"
#include "util/csv_table.hpp"
#include "util/number_format.hpp"

namespace blocksim::tuning {

namespace fs = std::filesystem;

std::vector<std::vector<double>> sweep_points(const Sweep& sweep) {
  std::vector<std::vector<double>> rows;
  const std::size_t n = sweep.axes.size();
  if (sweep.kind == Sweep::Kind::grid) {
    std::size_t total = 1;
    for (const auto& a : sweep.axes) total *= a.values.size();
    rows.reserve(total);
    std::vector<std::size_t> idx(n, 0);
    for (std::size_t r = 0; r < total; ++r) {
      std::vector<double> row(n);
      for (std::size_t k = 0; k < n; ++k) row[k] = sweep.axes[k].values[idx[k]];
      rows.push_back(std::move(row));
      for (std::size_t k = n; k-- > 0;) {  // the last axis varies fastest
        if (++idx[k] < sweep.axes[k].values.size()) break;
        idx[k] = 0;
      }
    }
  } else if (sweep.kind == Sweep::Kind::samples) {
    pso::Xoshiro256ss rng = pso::Xoshiro256ss::from_seed(sweep.seed);
    rows.reserve(sweep.samples);
    for (std::size_t s = 0; s < sweep.samples; ++s) {
      std::vector<double> row(n);
      for (std::size_t k = 0; k < n; ++k) {
        const double lo = sweep.axes[k].values[0], hi = sweep.axes[k].values[1];
        row[k] = lo + (hi - lo) * rng.uniform();
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::string default_sweep_dir(const std::string& spec) {
  return (fs::path("out") / "sweep" / fs::path(spec).stem()).string();
}

namespace {

// What every rank builds from the same command line: the spec, the diagram with the fixed parameters, the
// evaluator (the sweep does not tune: tunables in the spec are ignored, so their diagram values or --params
// apply).
struct SweepSetup {
  Spec spec, eval_spec;
  std::shared_ptr<const Diagram> diagram;
  std::unique_ptr<Evaluator> ev;

  explicit SweepSetup(const SweepArgs& a) : spec(load_spec(a.spec)) {
    require_sweep(spec);
    ParameterSet base;
    if (!a.params_file.empty()) base = ParameterSet::from_file(a.params_file);
    base.append(ParameterSet::from_set_args(a.sets));
    diagram = Diagram::load(spec.diagram, base);
    // The swept names must exist (at their place in the spec).
    ParameterSet probe;
    for (const auto& ax : spec.sweep.axes)
      probe.set(ax.name, parse_param_text(format_number(ax.values[0]), ax.loc), ax.loc);
    diagram->check_targets(probe);
    eval_spec = spec;
    eval_spec.tunables.clear();
    ev = std::make_unique<Evaluator>(diagram, eval_spec, a.threads);
  }

  // A row's swept values as parameters.
  ParameterSet set_of(std::span<const double> row) const {
    ParameterSet set;
    for (std::size_t k = 0; k < spec.sweep.axes.size(); ++k) set.set(spec.sweep.axes[k].name, row[k]);
    return set;
  }
};

}  // namespace

void serve_sweep(const SweepArgs& a, Cluster& cluster) {
  std::unique_ptr<SweepSetup> setup;
  std::string error;
  try {
    setup = std::make_unique<SweepSetup>(a);
  } catch (const InputError& e) {
    error = e.formatted();
  } catch (const std::exception& e) {
    error = e.what();
  }
  const SweepSetup* s = setup.get();
  cluster.serve(
      s ? s->ev.get() : nullptr, [s](std::span<const double> row) { return s->set_of(row); }, error);
}

SweepOutcome run_sweep(const SweepArgs& a, std::ostream& out, std::ostream& err) {
  const SweepSetup setup(a);
  const Spec& spec = setup.spec;
  for (const auto& w : setup.diagram->warnings()) err << w << "\n";
  Evaluator& ev = *setup.ev;

  const auto points = sweep_points(spec.sweep);
  const std::size_t naxes = spec.sweep.axes.size();
  std::vector<ParameterSet> sets;
  std::vector<double> values;  // the rows one after the other, for other ranks
  if (a.cluster) {
    values.reserve(points.size() * naxes);
    for (const auto& row : points) values.insert(values.end(), row.begin(), row.end());
  } else {
    sets.reserve(points.size());
    for (const auto& row : points) sets.push_back(setup.set_of(row));
  }
  std::vector<PointResult> results(points.size());
  const PointMap map = [&setup](std::span<const double> row) { return setup.set_of(row); };
  if (a.cluster) {
    a.cluster->watch(a.stop);
    a.cluster->set_loss_note("a sweep keeps no checkpoint: run it again");
  }

  // In chunks, for progress; the results do not depend on the chunking. On MPI ranks a chunk is a barrier
  // that leaves ranks idle while the last rows finish, so there are at most 50 of them.
  const auto start = std::chrono::steady_clock::now();
  std::size_t chunk = std::max<std::size_t>(4 * ev.threads(), 1);
  if (a.cluster)
    chunk =
        std::max<std::size_t>(chunk * static_cast<std::size_t>(a.cluster->size()), (points.size() + 49) / 50);
  Progress progress(err, a.terminal, "sweep", points.size(), 0, 0,
                    std::max<std::size_t>(points.size() / 10, 1));
  double best = std::numeric_limits<double>::infinity();
  std::size_t failed = 0;
  SweepOutcome oc;
  for (std::size_t first = 0; first < points.size(); first += chunk) {
    const std::size_t n = std::min(chunk, points.size() - first);
    const std::span<PointResult> part = std::span<PointResult>(results).subspan(first, n);
    if (a.cluster)
      a.cluster->evaluate(ev, map, naxes, std::span<const double>(values).subspan(first * naxes, n * naxes),
                          {}, part);
    else
      ev.evaluate_sets(std::span<const ParameterSet>(sets).subspan(first, n), part);
    for (std::size_t i = first; i < first + n; ++i) {
      if (results[i].ok) best = std::min(best, results[i].total);
      failed += results[i].ok ? 0 : 1;
    }
    if (!a.quiet)
      progress.update(first + n, best, failed,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const bool go_on = !a.after_chunk || a.after_chunk(first + n, points.size(), best, failed);
    if ((!go_on || (a.stop && a.stop->load())) && first + n < points.size()) {
      if (a.cluster) a.cluster->check_ranks();  // under mpirun, a lost rank also brings the signal
      if (!a.quiet) progress.finish();
      err << "interrupted after " << first + n << " of " << points.size() << " runs: no sweep.csv written\n";
      oc.interrupted = true;
      return oc;
    }
  }
  if (!a.quiet) progress.finish();

  const std::string dir = a.out.empty() ? default_sweep_dir(a.spec) : a.out;
  fs::create_directories(dir);
  oc.csv = (fs::path(dir) / "sweep.csv").string();
  std::string csv = "run";
  for (const auto& ax : spec.sweep.axes) csv += "," + csv_cell(ax.name);
  for (std::size_t k = 0; k < ev.objective().size(); ++k) csv += "," + csv_cell(ev.objective().term(k).name);
  csv += ",total,status,error\n";
  std::size_t best_run = 0;
  double sum = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t r = 0; r < points.size(); ++r) {
    const PointResult& p = results[r];
    csv += std::to_string(r + 1);
    for (const double v : points[r]) csv += "," + format_number(v);
    for (const double v : p.terms) csv += "," + format_number(v);
    csv += "," + format_number(p.total);
    csv += p.ok ? ",ok," : p.run_failed ? ",failed," : ",undefined,";
    csv += csv_cell(p.error) + "\n";
    ++oc.runs;
    if (p.run_failed)
      ++oc.failed;
    else if (!p.ok)
      ++oc.undefined;
    if (p.ok) {
      sum += p.total;
      if (p.total < lo) lo = p.total, best_run = r + 1;
      hi = std::max(hi, p.total);
    }
  }
  write_file_atomic(oc.csv, csv);
  if (a.quiet) return oc;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t ok = oc.runs - oc.failed - oc.undefined;
  const unsigned threads = a.cluster ? a.cluster->threads(ev) : ev.threads();
  out << oc.runs << " runs in " << Progress::duration(secs) << " on " << threads << " thread"
      << (threads == 1 ? "" : "s");
  if (a.cluster) out << " over " << a.cluster->size() << " rank" << (a.cluster->size() == 1 ? "" : "s");
  out << ": " << ok << " ok, " << oc.undefined << " with an undefined metric, " << oc.failed << " failed\n";
  if (ok > 0)
    out << "total: min " << format_number(lo) << " (run " << best_run << "), mean "
        << format_number(sum / static_cast<double>(ok)) << ", max " << format_number(hi) << "\n";
  out << "wrote " << oc.csv << "\n";
  return oc;
}

}  // namespace blocksim::tuning
