// At a solver stage between major steps only the blocks the derivatives read run, so an output that only a
// discrete block or a scope reads is read by nobody there: BlockIo::output_read says so, and a block may
// skip it (robot_dynamics' encoder angle under a sampled controller). The run is the same to the bit.
#include <gtest/gtest.h>

#include <cmath>

#include "blocks/framework/params.hpp"
#include "blocks/framework/registry.hpp"
#include "scheduler/context.hpp"
#include "scheduler/diagram.hpp"
#include "scheduler/simulator.hpp"
#include "tests/support/run_helpers.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

// What the probe's outputs() saw of output_read, counted over a run (the tests run one simulation at a time).
struct Seen {
  int stage_calls = 0, stage_reads_x = 0, stage_reads_coarse = 0;
  int major_calls = 0, major_reads_coarse = 0;
};
Seen seen;

// x' = u, x(0) = 1; outputs x and x rounded to 1e-3 (a coarse sensor), both from the state alone. It
// computes both whatever output_read says, so that skipping cannot change its outputs, only the counts.
class Probe final : public Block {
 public:
  explicit Probe(const Params&) {
    add_input("u", 1, {"rate"});
    add_output("x", 1, {"the state"}, /*feedthrough=*/false);
    add_output("coarse", 1, {"the state rounded to 1e-3"}, /*feedthrough=*/false);
    set_states(1, 0);
  }
  void initialize(const BlockIo& io) const override { io.x_mut()[0] = 1; }
  void outputs(const BlockIo& io) const override {
    if (io.major) {
      ++seen.major_calls;
      seen.major_reads_coarse += io.output_read(1);
    } else {
      ++seen.stage_calls;
      seen.stage_reads_x += io.output_read(0);
      seen.stage_reads_coarse += io.output_read(1);
    }
    io.out(0)[0] = io.x()[0];
    io.out(1)[0] = std::round(io.x()[0] * 1e3) / 1e3;
  }
  void derivatives(const BlockIo& io) const override { io.xdot()[0] = io.in(0)[0]; }
};

const Registry& probe_registry() {
  static const Registry r = [] {
    Registry r = builtin_registry();
    r.add("test", {.type = "probe",
                   .doc = "x' = u with an exact and a coarse output",
                   .params = {},
                   .sample_time = SampleTime::Continuous,
                   .make = factory<Probe>});
    return r;
  }();
  return r;
}

// x' = -x on rk4; the coarse output reaches a scope through a 10 ms zero-order hold only.
const char* kSampled = R"(name: stage_reads
solver: {method: rk4, t_end: 1.0, dt: 0.001, log_dt: 0.01}
blocks:
  - {name: probe, type: probe}
  - {name: neg,   type: gain, params: {k: -1}}
  - {name: hold,  type: zero_order_hold, sample_time: 0.01}
  - {name: scope, type: scope, params: {file: held.csv, labels: [coarse, x]}}
connections:
  - probe.x -> neg
  - neg -> probe.u
  - probe.coarse -> hold
  - hold -> scope.u1
  - probe.x -> scope.u2
)";

// The same, with an integrator that reads the coarse output too: a stage reads it there.
std::string with_stage_reader() {
  std::string text = kSampled;
  text.replace(text.find("connections:"), 12,
               "  - {name: sum_coarse, type: integrator}\n"
               "  - {name: sink, type: terminator}\n"
               "connections:\n"
               "  - probe.coarse -> sum_coarse\n"
               "  - sum_coarse -> sink");
  return text;
}

struct Observed {
  Seen seen;
  std::vector<double> coarse, x;
};

Observed run(const std::string& text) {
  testing::TempDir dir;
  const auto d = Diagram::load(dir.write("d.yaml", text), {}, probe_registry());
  Context ctx(d);
  seen = {};
  EXPECT_TRUE(simulate(ctx, d->solver()).ok);
  return {seen, testing::column(ctx, "scope", "coarse"), testing::column(ctx, "scope", "x")};
}

TEST(StageReads, AnOutputOnlyASampledBlockReadsIsNotReadAtStages) {
  const Observed r = run(kSampled);
  // rk4: three stages per step compute outputs (the first reuses the major step's), 1000 steps.
  EXPECT_EQ(r.seen.stage_calls, 3000);
  EXPECT_EQ(r.seen.stage_reads_x, r.seen.stage_calls);  // the gain feeding x' reads x at every stage
  EXPECT_EQ(r.seen.stage_reads_coarse, 0);
  EXPECT_GT(r.seen.major_calls, 1000);
  EXPECT_EQ(r.seen.major_reads_coarse, r.seen.major_calls);  // the hold reads it at major steps
}

TEST(StageReads, AStageReaderMakesItReadAndTheSampledRunIsTheSameToTheBit) {
  const Observed lean = run(kSampled), full = run(with_stage_reader());
  EXPECT_EQ(full.seen.stage_reads_coarse, full.seen.stage_calls);
  ASSERT_EQ(lean.coarse.size(), 101u);
  EXPECT_EQ(lean.coarse, full.coarse);
  EXPECT_EQ(lean.x, full.x);
  // The held value is the coarse reading of e^-t at the last 10 ms hit (rk4's error, ~1e-14 here, is far
  // below the 1e-3 grid except within it of a rounding edge, which these rows are not).
  for (size_t k = 0; k < lean.coarse.size(); k += 10) {
    const double t = 0.01 * static_cast<double>(k);
    EXPECT_NEAR(lean.coarse[k], std::round(std::exp(-t) * 1e3) / 1e3, 1e-12) << "t=" << t;
  }
}

}  // namespace
}  // namespace blocksim
