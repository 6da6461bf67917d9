// Engine overhead: the 6-joint PUMA 560 ISMC closed loop (diagrams/puma560/ismc_6dof.yaml) run through the
// engine, against the same equations written by hand as one plain C++ loop (same robot library calls, same
// rk4 at 1 ms over 10 s). The hand loop is the fastest code we could write for this problem with this robot
// library, so engine / hand is what the block-diagram machinery costs. Also the real-time factor (simulated
// seconds per wall second) of the 6-joint diagrams (continuous, and with the controller sampled at 1 kHz) and
// of the 3-link study-case diagrams (pid, smc, ismc). Each twice: robot blocks on the generic kernels
// (generated:0) and on the dynamics the build compiled from the robot file (generated:1).
// Run: build/bin/engine_overhead_bench (or make bench). Targets with generated dynamics: engine/hand <= 1.1,
// sampled 6-joint ISMC >= 1000x RT, continuous >= 500x, 3-link >= 2000x.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>

#include "codegen/generated_models.hpp"
#include "robot/robot.hpp"
#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"

namespace {

using namespace blocksim;
using robot::VectorJ;

RunOptions no_logs() {
  RunOptions o;
  o.record = false;
  return o;
}

std::string diagram_path(const std::string& name) {
  return BLOCKSIM_SOURCE_DIR "/diagrams/puma560/" + name;
}

// One engine run: load and compile once, one Context reused, scopes off (record=false) as in tuning.
struct EngineRun {
  std::shared_ptr<const Diagram> diagram;
  std::unique_ptr<Context> ctx;
  // generated: the robot blocks use the dynamics compiled from the robot file (else the generic kernels).
  EngineRun(const std::string& name, bool generated)
      : diagram(load(name, generated)), ctx(std::make_unique<Context>(diagram)) {}
  static std::shared_ptr<const Diagram> load(const std::string& name, bool generated) {
    blocksim::codegen::enable_generated_dynamics(generated);
    auto d = Diagram::load(diagram_path(name));
    blocksim::codegen::enable_generated_dynamics(true);
    return d;
  }
  double run() {  // returns simulated seconds
    const RunResult r = simulate(*ctx, diagram->solver(), no_logs());
    if (!r.ok) throw std::runtime_error(r.message);
    return r.t;
  }
};

// The same closed loop by hand. Written from ismc_6dof.yaml + plant.yaml + blocks/control/sliding_mode.cpp:
//   ref = 1 rad step at t = 0 on all joints (ref' = ref'' = 0), e = q - ref, de = qd,
//   s = de + 2 L e + L^2 xi, xi' = e, xi(0) = -(de + 2 L e) / L^2 = 2 / L (start_on_surface),
//   tau = M^(q)(-2 L de - L^2 e) + C^ qd + g^ + F^(qd) - K sat(s / phi) (the controller's model is the arm's
//   own: robot::controller_torque, as the block), plant qdd = fdyn(the same model, tau), which with
//   generated dynamics reuses the controller's factors through one memo, as the engine's Context does. The
//   diagram's forward kinematics (plant/fk -> tool, a terminator) feeds nothing observable, so the engine
//   does not run it, and a hand-written loop would not either.
class HandLoop {
 public:
  static constexpr int n = 6;
  static constexpr int kStates = 3 * n;  // xi, q, qd
  static constexpr double kLambda = 5.0;
  using State = std::array<double, kStates>;

  explicit HandLoop(bool generated)
      : plant_(robot::load_robot(BLOCKSIM_SOURCE_DIR "/diagrams/robots/puma560.yaml")), ctrl_(plant_) {
    if (generated) {
      blocksim::codegen::use_generated_dynamics(plant_);
      blocksim::codegen::use_generated_dynamics(ctrl_);
    }
  }

  double run(double t_end = 10.0, double h = 1e-3) {
    State x{};  // q0 = 0, qd0 = 0 (robot_dynamics defaults); xi on the surface
    for (int j = 0; j < n; ++j) x[j] = 2.0 / kLambda;
    const long steps = std::lround(t_end / h);
    State k1, k2, k3, k4, y;
    for (long i = 0; i < steps; ++i) {
      const double t = static_cast<double>(i) * h;
      f(t, x, k1);
      for (int j = 0; j < kStates; ++j) y[j] = x[j] + 0.5 * h * k1[j];
      f(t + 0.5 * h, y, k2);
      for (int j = 0; j < kStates; ++j) y[j] = x[j] + 0.5 * h * k2[j];
      f(t + 0.5 * h, y, k3);
      for (int j = 0; j < kStates; ++j) y[j] = x[j] + h * k3[j];
      f(t + h, y, k4);
      for (int j = 0; j < kStates; ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    q1_final_ = x[n];
    return static_cast<double>(steps) * h;
  }
  double q1_final() const { return q1_final_; }

 private:
  void f(double /*t*/, const State& x, State& xdot) {
    const Eigen::Map<const Eigen::VectorXd> xi(x.data(), n), q(x.data() + n, n), qd(x.data() + 2 * n, n);
    const double L = kLambda, K = 50.0, phi = 0.05;  // ismc_6dof.yaml parameters (lambda = mu)
    VectorJ e = q.array() - 1.0;                     // step final value 1, active from t = 0
    const VectorJ s = qd + 2 * L * e + L * L * xi;
    const VectorJ v = -2 * L * qd - L * L * e;
    VectorJ tau = robot::controller_torque(ctrl_, ws_ctrl_, q, qd, v, &memo_);
    for (int i = 0; i < n; ++i) tau[i] -= K * std::clamp(s[i] / phi, -1.0, 1.0);
    robot::fdyn(plant_, ws_plant_, q, qd, tau, qdd_, &memo_);
    for (int i = 0; i < n; ++i) xdot[i] = e[i], xdot[n + i] = qd[i], xdot[2 * n + i] = qdd_[i];
  }

  robot::RobotModel plant_, ctrl_;
  robot::Workspace ws_plant_, ws_ctrl_;
  robot::FactorsMemo memo_;
  VectorJ qdd_ = VectorJ::Zero(n);
  double q1_final_ = 0;
};

void report_rtf(benchmark::State& state, double simulated_total) {
  // Simulated seconds per wall second: a rate over the benchmark's measured (real) time.
  state.counters["rtf"] = benchmark::Counter(simulated_total, benchmark::Counter::kIsRate);
}

// state.range(0): 1 = generated dynamics, 0 = generic kernels.
void BM_engine(benchmark::State& state, const std::string& name) {
  EngineRun e(name, state.range(0) != 0);
  double simulated = 0;
  for (auto _ : state) simulated += e.run();
  report_rtf(state, simulated);
}

void BM_hand_ismc_6dof(benchmark::State& state) {
  HandLoop h(state.range(0) != 0);
  double simulated = 0;
  for (auto _ : state) simulated += h.run();
  report_rtf(state, simulated);
  state.counters["q1_final"] = h.q1_final();  // sanity: the loop converges to the 1 rad step
}

// The ratio in one benchmark, so that both sides run back to back under the same machine load (the machine
// is shared): alternate engine and hand runs, keep the fastest of each (the least disturbed).
void BM_engine_over_hand(benchmark::State& state) {
  const bool generated = state.range(0) != 0;
  EngineRun e("ismc_6dof.yaml", generated);
  HandLoop h(generated);
  // Thread CPU time, not wall time: the machine is shared and wall time mostly measures the waiting.
  const auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  double best_engine = 1e300, best_hand = 1e300;
  for (auto _ : state) {
    for (int rep = 0; rep < 5; ++rep) {
      const double t0 = cpu_now();
      e.run();
      const double t1 = cpu_now();
      h.run();
      const double t2 = cpu_now();
      best_engine = std::min(best_engine, t1 - t0);
      best_hand = std::min(best_hand, t2 - t1);
    }
  }
  state.counters["engine_s"] = best_engine;
  state.counters["hand_s"] = best_hand;
  state.counters["ratio"] = best_engine / best_hand;
  // Same equations: the engine's final q1 (from its scope) must match the hand loop's.
  const RunResult r = simulate(*e.ctx, e.diagram->solver(), RunOptions{});
  const ScopeLog* joints = e.ctx->log("joints");
  if (r.ok && joints && joints->rows() > 0)
    state.counters["q1_diff"] = std::abs(joints->at(joints->rows() - 1, 1) - h.q1_final());
}

void generic_and_generated(benchmark::internal::Benchmark* b) {
  b->ArgName("generated")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
}
BENCHMARK_CAPTURE(BM_engine, ismc_6dof, std::string("ismc_6dof.yaml"))->Apply(generic_and_generated);
BENCHMARK_CAPTURE(BM_engine, ismc_6dof_sampled, std::string("ismc_6dof_sampled.yaml"))
    ->Apply(generic_and_generated);
BENCHMARK(BM_hand_ismc_6dof)->Apply(generic_and_generated);
BENCHMARK(BM_engine_over_hand)->Apply(generic_and_generated)->Iterations(1);
BENCHMARK_CAPTURE(BM_engine, pid_3link, std::string("pid.yaml"))->Apply(generic_and_generated);
BENCHMARK_CAPTURE(BM_engine, smc_3link, std::string("smc.yaml"))->Apply(generic_and_generated);
BENCHMARK_CAPTURE(BM_engine, ismc_3link, std::string("ismc.yaml"))->Apply(generic_and_generated);

}  // namespace

BENCHMARK_MAIN();
