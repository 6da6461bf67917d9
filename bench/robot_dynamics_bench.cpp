// Robot dynamics kernels on the PUMA 560: inverse dynamics (RNEA), inertia matrix (CRBA), forward dynamics
// (CRBA + Cholesky), for the full 6-joint arm and the 3-joint reduced arm the paper simulates.
// Run: build/bench/robot_dynamics_bench  (or make bench). Aim: 6-joint rne <= 0.5 us, fdyn <= 1 us.
#include <benchmark/benchmark.h>

#include <random>

#include "robot/robot.hpp"

namespace {

using namespace blocksim::robot;

const RobotModel& puma(int joints) {
  static const RobotModel full = load_robot(BLOCKSIM_SOURCE_DIR "/diagrams/robots/puma560.yaml");
  static const RobotModel arm3 = reduced(full, 3, VectorJ::Zero(3));
  return joints == 6 ? full : arm3;
}

// A ring of random states, so the branch predictor and the trig functions see varied inputs.
struct States {
  static constexpr int kCount = 64;
  std::vector<VectorJ> q, qd, qdd;
  explicit States(int n) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int i = 0; i < kCount; ++i) {
      VectorJ a(n), b(n), c(n);
      for (int j = 0; j < n; ++j) a[j] = u(rng), b[j] = u(rng), c[j] = u(rng);
      q.push_back(a), qd.push_back(b), qdd.push_back(c);
    }
  }
};

// Times `step(m, ws, q, qd, qdd)` on the arm of state.range(0) joints, cycling through the ring of states.
template <class Step>
void over_states(benchmark::State& state, Step step) {
  const int n = static_cast<int>(state.range(0));
  const RobotModel& m = puma(n);
  const States s(n);
  Workspace ws;
  int i = 0;
  for (auto _ : state) {
    step(m, ws, s.q[i], s.qd[i], s.qdd[i]);
    i = (i + 1) % States::kCount;
  }
}

void BM_rne(benchmark::State& state) {
  over_states(state, [](const auto& m, auto& ws, const auto& q, const auto& qd, const auto& qdd) {
    VectorJ tau = rne(m, ws, q, qd, qdd);
    benchmark::DoNotOptimize(tau.data());
  });
}

void BM_inertia(benchmark::State& state) {
  over_states(state, [](const auto& m, auto& ws, const auto& q, const auto&, const auto&) {
    MatrixJ M = inertia(m, ws, q);
    benchmark::DoNotOptimize(M.data());
  });
}

void BM_fdyn(benchmark::State& state) {
  VectorJ qdd;
  over_states(state, [&qdd](const auto& m, auto& ws, const auto& q, const auto& qd, const auto& tau) {
    const bool ok = fdyn(m, ws, q, qd, tau, qdd);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(qdd.data());
  });
}

// What a sliding-mode controller evaluates per step on its own model: M(q) and C(q, qd) qd + g(q).
void BM_controller_terms(benchmark::State& state) {
  over_states(state, [](const auto& m, auto& ws, const auto& q, const auto& qd, const auto&) {
    MatrixJ M = inertia(m, ws, q);
    VectorJ h = nonlinear(m, ws, q, qd);
    benchmark::DoNotOptimize(M.data());
    benchmark::DoNotOptimize(h.data());
  });
}

BENCHMARK(BM_rne)->Arg(3)->Arg(6);
BENCHMARK(BM_inertia)->Arg(3)->Arg(6);
BENCHMARK(BM_fdyn)->Arg(3)->Arg(6);
BENCHMARK(BM_controller_terms)->Arg(3)->Arg(6);

}  // namespace

BENCHMARK_MAIN();
