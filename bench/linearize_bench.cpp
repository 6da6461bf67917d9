// blocksim linearize on the 6-joint ISMC diagram of the PUMA 560 (diagrams/puma560/ismc_6dof.yaml) at the
// pose a simulation reaches at t = 0.5 s: the arm with its controller, linearised from the torque to the
// joint angles with the loop opened at the torque. Time per linearisation and diagram evaluations per
// linearisation, against the 2 (n_x + n_u) + 1 of central differences (README, "Control design").
#include <benchmark/benchmark.h>

#include "design/linearize.hpp"

namespace {

using namespace blocksim;

void run(benchmark::State& state, bool differences) {
  auto d = Diagram::load(BLOCKSIM_SOURCE_DIR "/diagrams/puma560/ismc_6dof.yaml");
  design::LinearizeOptions o;
  o.in = {"ctrl.tau"}, o.out = {"plant/arm.q"}, o.open = {"ctrl.tau"}, o.at = 0.5, o.force_differences = differences;
  design::DiagramFunction f(d, o, d->solver());
  const Eigen::VectorXd x = f.x0(), u = Eigen::VectorXd::Zero(f.nu());
  long long evaluations = 0, runs = 0;
  std::string method;
  for (auto _ : state) {
    const design::LinearModel m = f.linearize(x, u);
    benchmark::DoNotOptimize(m.A.data());
    evaluations += m.evaluations, ++runs;
    method = m.method;
  }
  state.counters["nx"] = f.nx();
  state.counters["nu"] = f.nu();
  state.counters["evaluations"] = runs ? static_cast<double>(evaluations) / static_cast<double>(runs) : 0;
  state.counters["central_differences"] = 2.0 * (f.nx() + f.nu()) + 1;
  state.counters["exact"] = method == "exact" ? 1 : 0;
}

void BM_linearize_ismc6(benchmark::State& state) { run(state, false); }
void BM_linearize_ismc6_differences(benchmark::State& state) { run(state, true); }

}  // namespace

BENCHMARK(BM_linearize_ismc6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_linearize_ismc6_differences)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
