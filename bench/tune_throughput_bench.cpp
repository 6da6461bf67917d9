// Tuning throughput: evaluations per second of the tuner's evaluator (one Context per evaluation, simulate
// with logs in memory, objective from the logs) with 1 and 2 threads, on the PUMA ISMC tune spec
// (diagrams/puma560/ismc_tune.yaml; skipped when it does not exist) and on a cheap PD mass diagram.
// One benchmark iteration evaluates one swarm's worth of points (20), like one PSO iteration.
// Also the cost split of one evaluation: building the Context, simulating, computing the objective.
// Run: build/bench/tune_throughput_bench  (or make bench). Aim: 2 threads >= 1.8x the 1-thread rate.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tuning/evaluator.hpp"
#include "tuning/pso/rng.hpp"
#include "tuning/spec.hpp"

namespace {

using namespace blocksim;
namespace fs = std::filesystem;

constexpr std::size_t kBatch = 20;

const char* const kPdDiagram = R"(name: pd_mass
solver: {method: rk4, t_end: 10.0, dt: 0.001, log_dt: 0.001}
parameters: {kp: 4.0, kd: 1.0}
blocks:
  - {name: ref, type: step, params: {time: 0.0, initial: 0.0, final: 1.0}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: p, type: gain, params: {k: $kp}}
  - {name: d, type: gain, params: {k: $kd}}
  - {name: u, type: sum, params: {signs: "+-"}}
  - {name: vel, type: integrator, params: {x0: 0.0}}
  - {name: pos, type: integrator, params: {x0: 0.0}}
  - {name: scope, type: scope, params: {file: response.csv, labels: [x, r]}}
connections:
  - ref -> err.u1
  - pos -> err.u2
  - err -> p
  - p -> u.u1
  - vel -> d
  - d -> u.u2
  - u -> vel
  - vel -> pos
  - pos -> scope.u1
  - ref -> scope.u2
)";

const char* const kPdSpec = R"(diagram: pd.yaml
tunables:
  - {name: kp, lower: 1, upper: 25}
  - {name: kd, lower: 0.5, upper: 20, scale: log}
objective:
  terms:
    - {metric: mse, scope: scope, columns: [x], ref: [r]}
)";

// The cheap spec lives in a temporary folder for the benchmark's lifetime.
std::string pd_spec_path() {
  static const std::string path = [] {
    const fs::path dir = fs::temp_directory_path() / "blocksim_tune_bench";
    fs::create_directories(dir);
    std::ofstream(dir / "pd.yaml") << kPdDiagram;
    std::ofstream(dir / "pd_tune.yaml") << kPdSpec;
    return (dir / "pd_tune.yaml").string();
  }();
  return path;
}

struct Loaded {
  tuning::Spec spec;
  std::shared_ptr<const Diagram> diagram;
  std::vector<double> points;  // kBatch points per batch, several batches
  static constexpr std::size_t kBatches = 8;
};

const Loaded& load(const std::string& spec_path) {
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  auto& slot = cache[spec_path];
  if (!slot) {
    slot = std::make_unique<Loaded>();
    slot->spec = tuning::load_spec(spec_path);
    slot->diagram = Diagram::load(slot->spec.diagram);
    // Uniform points over the box (in search space, like a swarm's first iteration), fixed seed.
    pso::Xoshiro256ss rng = pso::Xoshiro256ss::from_seed(42);
    for (std::size_t i = 0; i < kBatch * Loaded::kBatches; ++i)
      for (const auto& t : slot->spec.tunables) {
        const double u = rng.uniform();
        slot->points.push_back(t.log_scale
                                   ? std::exp(std::log(t.lower) + u * (std::log(t.upper) - std::log(t.lower)))
                                   : t.lower + u * (t.upper - t.lower));
      }
  }
  return *slot;
}

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void BM_Evaluations(benchmark::State& state, const std::string& spec_path) {
  const Loaded& l = load(spec_path);
  tuning::Evaluator ev(l.diagram, l.spec, static_cast<unsigned>(state.range(0)));
  const pso::Problem problem = tuning::make_problem(l.spec, ev);
  const std::size_t dim = problem.dimension();
  std::vector<pso::Evaluation> out(kBatch);
  std::size_t batch = 0, failures = 0;
  const double cpu0 = process_cpu_seconds();
  const long faults0 = minor_faults();
  for (auto _ : state) {
    const std::span<const double> pts(l.points.data() + batch * kBatch * dim, kBatch * dim);
    ev.evaluate(problem, pts, out);
    for (const auto& e : out) failures += e.failed ? 1 : 0;
    batch = (batch + 1) % Loaded::kBatches;
  }
  const double evals = static_cast<double>(state.iterations() * kBatch);
  state.SetItemsProcessed(static_cast<int64_t>(evals));
  // CPU time of all threads per evaluation: unlike the wall-clock rate it does not depend on what else the
  // machine is running, and equal figures for 1 and 2 threads mean the workers do not slow each other down.
  state.counters["cpu_ms_per_eval"] = 1e3 * (process_cpu_seconds() - cpu0) / evals;
  state.counters["faults_per_eval"] = static_cast<double>(minor_faults() - faults0) / evals;
  state.counters["failed"] = static_cast<double>(failures);
  state.counters["threads"] = static_cast<double>(ev.threads());
}

// The parts of one evaluation, single-threaded, at the middle of the box.
ParameterSet middle_set(const tuning::Spec& spec) {
  ParameterSet set;
  for (const auto& t : spec.tunables)
    set.set(t.name, t.log_scale ? std::sqrt(t.lower * t.upper) : 0.5 * (t.lower + t.upper));
  return set;
}

void BM_ContextBuild(benchmark::State& state, const std::string& spec_path) {
  const Loaded& l = load(spec_path);
  const ParameterSet set = middle_set(l.spec);
  for (auto _ : state) {
    Context ctx(l.diagram, set);
    benchmark::DoNotOptimize(&ctx);
  }
}

void BM_Simulate(benchmark::State& state, const std::string& spec_path) {
  const Loaded& l = load(spec_path);
  Context ctx(l.diagram, middle_set(l.spec));
  const SolverSpec solver = tuning::solver_for(l.spec, l.diagram->solver());
  for (auto _ : state) {
    const RunResult r = simulate(ctx, solver);
    benchmark::DoNotOptimize(r.t);
  }
}

void BM_Objective(benchmark::State& state, const std::string& spec_path) {
  const Loaded& l = load(spec_path);
  Context ctx(l.diagram, middle_set(l.spec));
  simulate(ctx, tuning::solver_for(l.spec, l.diagram->solver()));
  const tuning::CompiledObjective obj(l.spec, ctx);
  tuning::ObjectiveWorkspace w;
  std::vector<double> values(obj.size());
  for (auto _ : state) {
    benchmark::DoNotOptimize(obj.compute(ctx, w, values));
    benchmark::DoNotOptimize(values.data());
  }
}

void register_all(const std::string& name, const std::string& spec_path) {
  benchmark::RegisterBenchmark(("evaluations/" + name).c_str(), BM_Evaluations, spec_path)
      ->Arg(1)
      ->Arg(2)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("context_build/" + name).c_str(), BM_ContextBuild, spec_path)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("simulate/" + name).c_str(), BM_Simulate, spec_path)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("objective/" + name).c_str(), BM_Objective, spec_path)
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::string ismc = BLOCKSIM_SOURCE_DIR "/diagrams/puma560/ismc_tune.yaml";
  if (fs::exists(ismc)) {
    register_all("puma_ismc", ismc);
  } else {
    std::fprintf(stderr, "note: %s not found; the PUMA ISMC figures are skipped\n", ismc.c_str());
  }
  register_all("pd_mass", pd_spec_path());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
