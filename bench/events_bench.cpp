// What events cost: a bouncing ball (diagrams/examples/bouncing_ball.yaml's blocks, e = 0.9) run on dopri5
// to just past its 50th impact, against the same diagram with the velocity integrator's reset left out (free
// fall over the same time: the same blocks and tolerances, no surface, no event). Also the CVODE solvers on
// the same pair, and the solve of each with its step count, so that the cost per step and per event can be
// read off. And the real arm (diagrams/puma560/real_arm/pid.yaml: the 3-joint PUMA with drive limits,
// encoders and a 1 kHz PID) on dopri5: with the plant's stick/slip friction events (the default), with
// friction off (no surface, no event), and with stick_slip: false (friction by the sign of the rate, no
// event; its chatter makes it so slow that it runs 0.2 s only, next to the events run over the same 0.2 s).
// Each reports the wall time per simulated second (wall_per_sim_s). Run: build/bin/events_bench (or make
// bench).
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"

namespace {

using namespace blocksim;

constexpr double kG = 9.81, kE = 0.9, kH0 = 1.0;

// t50 = t1 + (2 v1 / g) e (1 - e^49) / (1 - e), t1 = sqrt(2 h0 / g), v1 = g t1.
double fiftieth_impact() {
  const double t1 = std::sqrt(2 * kH0 / kG), v1 = kG * t1;
  return t1 + (2 * v1 / kG) * kE * (1 - std::pow(kE, 49)) / (1 - kE);
}

std::string ball(const std::string& method, bool bounces) {
  const std::string reset = bounces ? ", reset: falling, x0_source: external, state_port: true" : "";
  std::string text =
      "name: ball\nsolver: {method: " + method + ", t_end: " + std::to_string(fiftieth_impact() + 1e-3) +
      ", log_dt: 0.01, rtol: 1.0e-8, atol: 1.0e-10}\n"
      "blocks:\n"
      "  - {name: vel, type: integrator, params: {x0: 0" +
      reset +
      "}}\n"
      "  - {name: pos, type: integrator, params: {x0: 1}}\n"
      "  - {name: g, type: constant, params: {value: -9.81}}\n"
      "  - {name: bounce, type: gain, params: {k: -0.9}}\n"
      "  - {name: scope, type: scope, params: {file: ball.csv, labels: [x, v]}}\n"
      "connections:\n  - g -> vel.u\n  - vel.y -> pos.u\n  - pos.y -> scope.u1\n  - vel.y -> scope.u2\n";
  if (bounces)
    text += "  - pos.y -> vel.reset\n  - vel.state -> bounce\n  - bounce -> vel.x0\n";
  else
    text += "  - vel.y -> bounce\n";
  return text;
}

void BM_ball(benchmark::State& state, std::string method, bool bounces) {
  const auto path = std::filesystem::temp_directory_path() / ("blocksim_events_bench_" + method + ".yaml");
  std::ofstream(path) << ball(method, bounces);
  auto d = Diagram::load(path.string());
  std::filesystem::remove(path);
  Context ctx(d);
  RunOptions opt;
  opt.record = false;
  RunResult r;
  for (auto _ : state) {
    r = simulate(ctx, d->solver(), opt);
    if (!r.ok) throw std::runtime_error(r.message);
  }
  if (bounces && r.stats.events < 50) throw std::runtime_error("fewer than 50 impacts");
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["evaluations"] = static_cast<double>(r.stats.evaluations);
  state.counters["events"] = static_cast<double>(r.stats.events);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void replace_once(std::string& s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  if (at == std::string::npos) throw std::runtime_error("real_arm diagram changed: no '" + from + "'");
  s.replace(at, from.size(), to);
}

// The shipped real-arm PID diagram and its plant, on dopri5 over t_end, the plant's robot_dynamics given
// `plant_params` besides its own.
void BM_real_arm(benchmark::State& state, std::string plant_params, double t_end) {
  const std::filesystem::path src = BLOCKSIM_SOURCE_DIR "/diagrams/puma560/real_arm";
  std::string pid = read_text(src / "pid.yaml"), plant = read_text(src / "plant.yaml");
  replace_once(pid, "method: rk4, t_end: 10.0, dt: 0.001",
               "method: dopri5, t_end: " + std::to_string(t_end) + ", rtol: 1.0e-6, atol: 1.0e-8");
  replace_once(plant, "model: puma560", "model: '" BLOCKSIM_SOURCE_DIR "/diagrams/robots/puma560.yaml'");
  replace_once(plant, "friction_scale: $friction_scale}",
               "friction_scale: $friction_scale" + plant_params + "}");
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("blocksim_events_bench_arm_" + std::to_string(static_cast<long long>(std::time(nullptr))));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "plant.yaml") << plant;
  std::ofstream(dir / "pid.yaml") << pid;
  auto d = Diagram::load((dir / "pid.yaml").string());
  std::filesystem::remove_all(dir);
  Context ctx(d);
  RunOptions opt;
  opt.record = false;
  RunResult r;
  double wall = 0;
  for (auto _ : state) {
    r = simulate(ctx, d->solver(), opt);
    if (!r.ok) throw std::runtime_error(r.message);
    wall += r.stats.solve_seconds;
  }
  state.counters["sim_seconds"] = t_end;
  state.counters["wall_per_sim_s"] = wall / static_cast<double>(state.iterations()) / t_end;
  state.counters["steps"] = static_cast<double>(r.stats.steps);
  state.counters["evaluations"] = static_cast<double>(r.stats.evaluations);
  state.counters["events"] = static_cast<double>(r.stats.events);
}

BENCHMARK_CAPTURE(BM_ball, dopri5_events, std::string("dopri5"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ball, dopri5_free_fall, std::string("dopri5"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ball, bdf_events, std::string("bdf"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ball, bdf_free_fall, std::string("bdf"), false)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(BM_real_arm, dopri5_friction_events, std::string(), 10.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_real_arm, dopri5_friction_off, std::string(", friction: false"), 10.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_real_arm, dopri5_friction_events_200ms, std::string(), 0.2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_real_arm, dopri5_sign_friction_200ms, std::string(", stick_slip: false"), 0.2)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
