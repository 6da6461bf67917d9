// No heap allocation per simulation step: operator new and malloc are counted in this test program (glibc's
// __libc_malloc behind the counters; Eigen allocates with malloc, the rest of the engine with operator new).
// A run's setup (reset, first step) may allocate; the steps after it must not. So the same Context runs a
// short and a long simulation with record=false (as tuning does), after a warm-up run: the long run has 10x
// the steps, so any per-step allocation makes its count larger than the short run's.
// Not built with AddressSanitizer, which owns malloc itself.
#include <gtest/gtest.h>

#include "tests/support/alloc_guard.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

#if BLOCKSIM_ALLOCATIONS_COUNTED
// Allocations made by one simulate() of `t_end` seconds: with record=false (as tuning does), or streaming
// every scope to files in `stream_dir` (as `blocksim run` does).
long count_run(Context& ctx, SolverSpec solver, double t_end, RunResult& result,
               const std::string& stream_dir = "") {
  solver.t_end = t_end;
  RunOptions options;
  options.record = !stream_dir.empty();
  options.stream_dir = stream_dir;
  const long before = ::blocksim::testing::allocation_count();
  result = simulate(ctx, solver, options);
  return ::blocksim::testing::allocation_count() - before;
}
#endif

// `file`: in diagrams/puma560/, or an absolute path.
void expect_no_per_step_allocation(const std::string& file, const std::string& stream_dir = "") {
#if !BLOCKSIM_ALLOCATIONS_COUNTED
  (void)file, (void)stream_dir;
  GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
#else
  const long before_load = ::blocksim::testing::allocation_count();
  const auto diagram =
      Diagram::load(file.front() == '/' ? file : BLOCKSIM_SOURCE_DIR "/diagrams/puma560/" + file);
  ASSERT_GT(::blocksim::testing::allocation_count(), before_load)
      << "the counter is not live: loading a diagram allocates";
  Context ctx(diagram);
  RunResult r;
  count_run(ctx, diagram->solver(), 1.0, r, stream_dir);  // warm-up: first-run buffers
  ASSERT_TRUE(r.ok) << r.message;
  const long short_run = count_run(ctx, diagram->solver(), 1.0, r, stream_dir);
  ASSERT_TRUE(r.ok) << r.message;
  const long short_steps = r.stats.steps;
  const long long_run = count_run(ctx, diagram->solver(), 10.0, r, stream_dir);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_GT(r.stats.steps, 9 * short_steps);  // the long run really has more steps
  EXPECT_EQ(long_run, short_run) << "per-step allocations: " << long_run - short_run << " extra over "
                                 << r.stats.steps - short_steps << " extra steps";
  // Printed for the bench table (scripts/bench.sh greps "[ alloc    ]"): the extra allocations of the long
  // run.
  std::printf(
      "[ alloc    ] %s%s: %ld extra allocations over %lld extra steps (%ld in a %lld-step run, %ld in a "
      "%ld-step run)\n",
      file.c_str(), stream_dir.empty() ? "" : " streaming its scopes", long_run - short_run,
      r.stats.steps - short_steps, long_run, r.stats.steps, short_run, short_steps);
#endif
}

TEST(StepAllocation, Ismc3LinkDoesNotAllocatePerStep) {
  expect_no_per_step_allocation("ismc.yaml");
}

TEST(StepAllocation, Ismc6DofDoesNotAllocatePerStep) {
  expect_no_per_step_allocation("ismc_6dof.yaml");
}

// Streaming the scopes to CSV (blocksim run): a row is formatted into a fixed buffer, written out when full.
TEST(StepAllocation, StreamingScopesDoesNotAllocatePerStep) {
  const auto dir = std::filesystem::temp_directory_path() / "blocksim_step_alloc_stream";
  expect_no_per_step_allocation("ismc.yaml", dir.string());
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
}

// Enabled and triggered subsystems: their transitions rebuild the execution lists in place. Enables and
// triggers are sines (located crossings), not pulses: a pulse's breakpoints are listed once per run, in a
// list as long as the run.
TEST(StepAllocation, ConditionalSubsystemsDoNotAllocatePerStep) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "blocksim_step_alloc_conditional";
  fs::create_directories(dir);
  const auto write = [&](const char* name, const char* text) {
    std::FILE* f = std::fopen((dir / name).string().c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text, f);
    std::fclose(f);
  };
  write("timer.yaml", R"(name: timer
blocks:
  - {name: one, type: constant, params: {value: 1}}
  - {name: x, type: integrator, params: {x0: 0}}
  - {name: y, type: outport}
connections: [one -> x, x -> y]
)");
  write("counter.yaml", R"(name: counter
blocks:
  - {name: one, type: constant, params: {value: 1}}
  - {name: s, type: sum, params: {signs: "++"}}
  - {name: z, type: unit_delay, params: {x0: 0}}
  - {name: y, type: outport}
connections: [one -> s.u1, z -> s.u2, s -> z, s -> y]
)");
  write("top.yaml", R"(name: top
solver: {method: dopri5, t_end: 1.0, log_dt: 0.01, max_step: 0.001}
blocks:
  - {name: p, type: sine, params: {frequency: 31}}
  - {name: w, type: sine, params: {frequency: 20}}
  - {name: a, type: subsystem, params: {file: timer.yaml, enable: true, on_enable: reset, while_disabled: reset}}
  - {name: b, type: subsystem, params: {file: timer.yaml, enable: true}}
  - {name: c, type: subsystem, params: {file: counter.yaml, trigger: either}}
  - {name: scope, type: scope, params: {labels: [a, b, c]}}
connections: [p -> a.enable, w -> b.enable, w -> c.trigger, a -> scope.u1, b -> scope.u2, c -> scope.u3]
)");
  expect_no_per_step_allocation((dir / "top.yaml").string());
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// Algebraic loops solved by Newton's method at every evaluation (major steps and rk4 stages): the solver's
// vectors, matrix and LU are the Context's, allocated once.
TEST(StepAllocation, AlgebraicLoopsDoNotAllocatePerStep) {
  testing::TempDir dir;
  const std::string path = dir.write("loops.yaml", R"yaml(name: loops
algebraic_loops: solve
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: x, type: integrator, params: {x0: 2}}
  - {name: s, type: sum, params: {signs: "+-"}}
  - {name: half, type: gain, params: {k: 0.5}}
  - {name: f, type: function, params: {expr: "cos(u0) - 0.1 * u0^3"}}
  - {name: s2, type: sum, params: {signs: "++"}}
  - {name: neg, type: gain, params: {k: -1}}
  - {name: scope, type: scope, params: {labels: [x, y]}}
connections: [x -> s.u1, half -> s.u2, s -> half, s -> s2.u1, f -> s2.u2, s2 -> f, s2 -> neg, neg -> x,
              x -> scope.u1, s2 -> scope.u2]
)yaml");
  expect_no_per_step_allocation(path);
}

// bdf with the Jacobian from the blocks' partials (scheduler/jacobian.cpp): its seeds, rows and partial
// matrices are laid out once per run. A stiff pair driven by a sine and fed back through a saturation times
// the sine, max_step bounding the steps so that the longer run has ten times as many.
TEST(StepAllocation, BlockJacobianDoesNotAllocatePerStep) {
  testing::TempDir dir;
  const std::string path = dir.write("stiff.yaml", R"yaml(name: stiff
solver: {method: bdf, t_end: 1.0, max_step: 0.002}
blocks:
  - {name: drive, type: sine, params: {frequency: 3}}
  - {name: x, type: integrator, params: {x0: [0.0, 0.0]}}
  - {name: A, type: gain, params: {k: [[-1000, 1], [1, -2]]}}
  - {name: lim, type: saturation, params: {lower: -0.8, upper: 0.8}}
  - {name: sq, type: product, params: {ops: "**"}}
  - {name: s, type: sum, params: {signs: "+++"}}
  - {name: scope, type: scope, params: {labels: [x1, x2]}}
connections: [x -> A, x -> lim, lim -> sq.u1, drive -> sq.u2, sq -> s.u1, A -> s.u2, drive -> s.u3, s -> x,
              x -> scope]
)yaml");
  expect_no_per_step_allocation(path);
}

// The transport delays in feedback loops, under dopri5 and rk4: recording into and reading from their
// history rings works in the Context's discrete states only. (max_step keeps dopri5's steps even, so that
// the long run has ten times the steps: they would grow as the variable delay does.)
TEST(StepAllocation, TransportDelaysDoNotAllocatePerStep) {
  testing::TempDir dir;
  for (const char* solver :
       {"{method: dopri5, t_end: 1.0, max_step: 0.005}", "{method: rk4, t_end: 1.0, dt: 0.001}"}) {
    const std::string path = dir.write("delays.yaml", std::string(R"yaml(name: delays
solver: )yaml") + solver + R"yaml(
blocks:
  - {name: drive, type: sine, params: {frequency: 3}}
  - {name: sum, type: sum, params: {signs: "+--"}}
  - {name: x, type: integrator, params: {x0: [1, 0]}}
  - {name: dl, type: transport_delay, params: {delay: [0.05, 0.0731], buffer_size: 256}}
  - {name: tau, type: ramp, params: {slope: 0.01, initial: 0.02}}
  - {name: vdl, type: variable_transport_delay, params: {max_delay: 0.1, buffer_size: 256}}
  - {name: scope, type: scope, params: {labels: [x1, x2]}}
connections: [drive -> sum.u1, dl -> sum.u2, vdl -> sum.u3, sum -> x, x -> dl, x -> vdl.u, tau -> vdl.tau,
              x -> scope]
)yaml");
    expect_no_per_step_allocation(path);
  }
}

// The linear, memory, lookup and generator blocks in one loop, under dopri5 (a plant with states) with
// sampled blocks: their outputs and updates work in the Context's buffers only. (The generators' square,
// sawtooth and random waves are left out: their breakpoints are listed once per run, in a vector that
// grows with t_end, which this comparison of a short and a long run would count.)
TEST(StepAllocation, LinearAndGeneratorBlocksDoNotAllocatePerStep) {
  testing::TempDir dir;
  const std::string path = dir.write("linear.yaml", R"yaml(name: linear
solver: {method: dopri5, t_end: 1.0, log_dt: 0.01}
blocks:
  - {name: sq, type: signal_generator, params: {waveform: sine, frequency: 3}}
  - {name: rnd, type: signal_generator, params: {waveform: sine, amplitude: 1.5, frequency: 0.7}}
  - {name: sweep, type: chirp, params: {f0: 0.5, f1: 5, target_time: 1}}
  - {name: map, type: lookup_2d, params: {rows: [-1, 0, 1], cols: [-1, 1], table: [[0, 1], [1, 2], [2, 4]]}}
  - {name: err, type: sum, params: {signs: "++-"}}
  - {name: ctrl, type: discrete_transfer_fcn, sample_time: 0.01, params: {num: [2, -1.9], den: [1, -1]}}
  - {name: filt, type: discrete_filter, sample_time: 0.01, params: {num: [0.5, 0.5], den: [1, -0.3]}}
  - {name: dzp, type: discrete_zero_pole, sample_time: 0.01, params: {zeros: [0.2], poles: [[0.5, 0.3]]}}
  - {name: dss, type: discrete_state_space, sample_time: 0.01,
     params: {A: [[0.9, 0.1], [0, 0.8]], B: [[0], [1]], C: [[1, 0]], D: [[0.1]]}}
  - {name: plant, type: zero_pole, params: {poles: [[-1, 2]], gain: 5}}
  - {name: mem, type: memory}
  - {name: scope, type: scope, params: {labels: [y, f, z, s]}}
connections: [sq -> err.u1, map -> err.u2, mem -> err.u3, rnd -> map.u1, sweep -> map.u2, err -> ctrl,
              ctrl -> filt, filt -> dzp, dzp -> dss, dss -> plant, plant -> mem, plant -> scope.u1,
              filt -> scope.u2, dzp -> scope.u3, dss -> scope.u4]
)yaml");
  expect_no_per_step_allocation(path);
}

// from_file: its CSV is read once, when the diagram loads; outputs() only searches and interpolates. Its rows
// end before the short run does (hold after them), so both runs list the same breakpoints and the comparison
// counts the steps alone. Linear interpolation on dopri5 and zoh with a jump on rk4.
TEST(StepAllocation, FromFileDoesNotAllocatePerStep) {
  testing::TempDir dir;
  dir.write("signal.csv", "t,a,b\n0,0,1\n0.25,1,0.5\n0.5,1,-2\n0.5,3,-1\n0.875,-1,0\n");
  for (const char* solver : {"{method: dopri5, t_end: 1.0, log_dt: 0.01, max_step: 0.01}",
                             "{method: rk4, t_end: 1.0, dt: 0.01}"}) {
    SCOPED_TRACE(solver);
    const std::string path =
        dir.write("from_file.yaml", std::string("name: from_file\nsolver: ") + solver + R"yaml(
blocks:
  - {name: lin, type: from_file, params: {file: signal.csv}}
  - {name: held, type: from_file, params: {file: signal.csv, columns: [b], interpolation: zoh}}
  - {name: x, type: integrator, params: {x0: [0, 0]}}
  - {name: scope, type: scope, params: {labels: [a, b, held], inputs: 2}}
connections: [lin -> x, x -> scope.u1, held -> scope.u2]
)yaml");
    expect_no_per_step_allocation(path);
  }
}

}  // namespace
}  // namespace blocksim
