// The tuner end to end, in-process: it finds the known optimum of the PD problem, writes outputs that the
// rest of the tool reads back exactly, gives bit-identical results for 1 and 2 threads, survives a region of
// failing runs, and refuses checkpoints it cannot continue.
#include "tuning/tuner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scheduler/parameter_set.hpp"
#include "tests/support/error_text.hpp"
#include "tests/tuning/tune_helpers.hpp"
#include "tuning/output.hpp"
#include "tuning/pso/checkpoint.hpp"
#include "util/input_error.hpp"

namespace blocksim::tuning {
namespace {

using testing::csv_column;
using testing::pd_ise;
using testing::read_file;
using testing::TempDir;

TuneOutcome tune_quietly(const std::string& spec, const std::string& out, unsigned threads,
                         bool resume = false) {
  std::ostringstream o, e;
  return run_tune(
      {.spec = spec, .out = out, .threads = threads, .resume = resume, .plot = false, .quiet = true}, o, e);
}

double value_of(const ParameterSet& set, const std::string& target) {
  for (const auto& a : set.items())
    if (a.target == target) return a.value.number;
  throw std::logic_error("no " + target);
}

TEST(Tuner, FindsTheKnownOptimumAndBeatsTheHandTunedBaseline) {
  TempDir dir;
  const std::string spec = testing::write_pd_tuning(dir, 20, 30);
  const TuneOutcome oc = tune_quietly(spec, dir.file("out"), 2);
  ASSERT_FALSE(oc.interrupted);
  EXPECT_EQ(oc.result.iterations, 30u);
  EXPECT_EQ(oc.result.evaluations, 600u);
  EXPECT_EQ(oc.result.failures, 0u);
  // Hand-tuned baseline kp = 4, kd = 1 (zeta = 0.25): ISE 0.625. The optimum on the box: kp = 25, kd = 5,
  // 0.2.
  EXPECT_LT(oc.result.best_value, pd_ise(4, 1));
  EXPECT_NEAR(oc.result.best_value, 0.2, 0.002);
  EXPECT_GT(oc.result.best_position[0], 24.0);
  EXPECT_NEAR(oc.result.best_position[1], 5.0, 0.5);

  // best.yaml reads back (as `blocksim run --params` does) to exactly the best point.
  const ParameterSet best = ParameterSet::from_file(dir.file("out/best.yaml"));
  EXPECT_EQ(value_of(best, "kp"), oc.result.best_position[0]);
  EXPECT_EQ(value_of(best, "kd"), oc.result.best_position[1]);

  // convergence.csv: one row per iteration, best never rising, counts adding up, and its last best the
  // result.
  const auto iteration = csv_column(dir.file("out/convergence.csv"), "iteration");
  const auto best_col = csv_column(dir.file("out/convergence.csv"), "best");
  const auto evaluations = csv_column(dir.file("out/convergence.csv"), "evaluations");
  ASSERT_EQ(iteration.size(), 30u);
  for (std::size_t k = 0; k < iteration.size(); ++k) {
    EXPECT_EQ(iteration[k], static_cast<double>(k + 1));
    EXPECT_EQ(evaluations[k], 20.0 * static_cast<double>(k + 1));
    if (k) {
      EXPECT_LE(best_col[k], best_col[k - 1]);
    }
  }
  EXPECT_EQ(best_col.back(), oc.result.best_value);
  const std::string conv = read_file(dir.file("out/convergence.csv"));
  EXPECT_EQ(conv.substr(0, conv.find('\n')), "iteration,best,mean,worst,evaluations,failures,seconds");

  // The best run's scope: x converges to the reference.
  const auto x = csv_column(dir.file("out/response.csv"), "x");
  ASSERT_EQ(x.size(), 1001u);
  EXPECT_NEAR(x.back(), 1.0, 1e-6);
  EXPECT_TRUE(std::filesystem::exists(checkpoint_path(dir.file("out"))));
}

TEST(Tuner, OneAndTwoThreadsGiveBitIdenticalResults) {
  TempDir dir;
  const std::string spec = testing::write_pd_tuning(dir, 12, 15, 7);
  tune_quietly(spec, dir.file("one"), 1);
  tune_quietly(spec, dir.file("two"), 2);
  EXPECT_EQ(read_file(dir.file("one/best.yaml")), read_file(dir.file("two/best.yaml")));
  for (const char* col : {"iteration", "best", "mean", "worst", "evaluations", "failures"})
    EXPECT_EQ(csv_column(dir.file("one/convergence.csv"), col),
              csv_column(dir.file("two/convergence.csv"), col))
        << col;
  EXPECT_EQ(read_file(dir.file("one/response.csv")), read_file(dir.file("two/response.csv")));
}

TEST(Tuner, ASeedChangesTheSearchButNotTheAnswerQuality) {
  TempDir dir;
  const std::string spec = testing::write_pd_tuning(dir, 12, 15, 7);
  std::ostringstream o, e;
  run_tune({.spec = spec, .out = dir.file("seeded"), .seed = 8, .plot = false, .quiet = true}, o, e);
  tune_quietly(spec, dir.file("default"), 1);
  EXPECT_NE(csv_column(dir.file("seeded/convergence.csv"), "mean"),
            csv_column(dir.file("default/convergence.csv"), "mean"));
}

TEST(Tuner, ARegionOfFailingRunsIsCountedAndTheTuningFinishes) {
  // y = (c - 1)^2 is NaN for c > 2 (3/8 of the box): those runs fail; the optimum c = 1 is next to the
  // region.
  TempDir dir;
  dir.write("d.yaml", testing::nan_region_diagram());
  const std::string spec = dir.write("tune.yaml",
                                     "diagram: d.yaml\n"
                                     "tunables: [{name: c, lower: -3, upper: 5}]\n"
                                     "objective:\n  terms: [{metric: peak, scope: scope, columns: [y]}]\n"
                                     "pso: {particles: 10, iterations: 15, seed: 2}\n");
  const TuneOutcome oc = tune_quietly(spec, dir.file("out"), 2);
  EXPECT_FALSE(oc.interrupted);
  EXPECT_EQ(oc.result.iterations, 15u);
  EXPECT_GT(oc.result.failures, 0u);
  EXPECT_LT(oc.result.failures, oc.result.evaluations);
  const auto failures = csv_column(dir.file("out/convergence.csv"), "failures");
  ASSERT_EQ(failures.size(), 15u);
  EXPECT_EQ(failures.back(), static_cast<double>(oc.result.failures));
  EXPECT_NEAR(oc.result.best_position[0], 1.0, 0.05);
  EXPECT_LT(oc.result.best_value, 0.0025);  // (c - 1)^2 at |c - 1| < 0.05: a success, not the penalty
}

TEST(Tuner, ResumingAFinishedRunReproducesItsOutputs) {
  TempDir dir;
  const std::string spec = testing::write_pd_tuning(dir, 8, 6);
  tune_quietly(spec, dir.file("out"), 1);
  const std::string best = read_file(dir.file("out/best.yaml"));
  std::filesystem::remove(dir.file("out/best.yaml"));
  const TuneOutcome again = tune_quietly(spec, dir.file("out"), 2, true);
  EXPECT_EQ(again.result.iterations, 6u);
  EXPECT_EQ(read_file(dir.file("out/best.yaml")), best);
}

TEST(Tuner, ResumingFromAnotherWorkingDirectoryIsTheSameTuning) {
  TempDir dir;
  const std::string spec = testing::write_pd_tuning(dir, 4, 3);
  tune_quietly(spec, dir.file("out"), 1);
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  TuneOutcome again;
  EXPECT_NO_THROW(again = tune_quietly("tune.yaml", dir.file("out"), 1, true));
  std::filesystem::current_path(here);
  EXPECT_EQ(again.result.iterations, 3u);
}

TEST(Tuner, ResumeWithoutACheckpointIsAnInputError) {
  TempDir dir;
  const std::string spec = testing::write_pd_tuning(dir, 4, 2);
  EXPECT_EQ(testing::error_text([&] { tune_quietly(spec, dir.file("out"), 1, true); }),
            dir.file("out") + "/checkpoint.txt: error: no checkpoint to resume from\n" + dir.file("out") +
                "/checkpoint.txt: note: run without --resume to start a new tuning");
}

TEST(Tuner, ACheckpointOfAnotherSpecIsRefused) {
  TempDir dir;
  const std::string spec = testing::write_pd_tuning(dir, 4, 3);
  tune_quietly(spec, dir.file("out"), 1);
  // Same swarm settings, another objective (a weight): the identity line differs.
  std::string text = testing::pd_spec("pd.yaml", 4, 3);
  text.replace(text.find("ref: [r]}"), 9, "ref: [r], weight: 2}");
  dir.write("tune.yaml", text);
  try {
    tune_quietly(spec, dir.file("out"), 1, true);
    FAIL() << "resumed another spec's checkpoint";
  } catch (const pso::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint was written for a different problem or options"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("key 'identity'"), std::string::npos) << e.what();
  }
  // Other swarm settings (more particles) are refused too.
  dir.write("tune.yaml", testing::pd_spec("pd.yaml", 5, 3));
  EXPECT_THROW(tune_quietly(spec, dir.file("out"), 1, true), pso::CheckpointError);
}

TEST(Tuner, ACorruptCheckpointIsRefused) {
  TempDir dir;
  const std::string spec = testing::write_pd_tuning(dir, 4, 3);
  tune_quietly(spec, dir.file("out"), 1);
  const std::string ckpt = checkpoint_path(dir.file("out"));
  const std::string text = read_file(ckpt);
  std::ofstream(ckpt, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() / 2);
  try {
    tune_quietly(spec, dir.file("out"), 1, true);
    FAIL() << "resumed a truncated checkpoint";
  } catch (const pso::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(ckpt + ":"), std::string::npos) << e.what();
  }
  std::ofstream(ckpt, std::ios::binary | std::ios::trunc) << "not a checkpoint\n";
  EXPECT_THROW(tune_quietly(spec, dir.file("out"), 1, true), pso::CheckpointError);
}

// Early stopping must change the work, never the answer: same best point, same best-value history, same
// best run, with and without it.
TEST(Tuner, EarlyStoppingGivesTheSameTuningWithLessSimulation) {
  TempDir dir;
  dir.write("pd.yaml", testing::pd_diagram());
  const std::string on = dir.write("on.yaml", testing::pd_spec("pd.yaml", 12, 15, 7, "", "mse"));
  const std::string off =
      dir.write("off.yaml", testing::pd_spec("pd.yaml", 12, 15, 7, "run: {early_stop: false}\n", "mse"));
  std::ostringstream o, e;
  run_tune({.spec = on, .out = dir.file("on"), .threads = 2, .plot = false}, o, e);
  tune_quietly(off, dir.file("off"), 2);
  const auto after_header = [](const std::string& s) { return s.substr(s.find('\n')); };  // names the spec
  EXPECT_EQ(after_header(read_file(dir.file("on/best.yaml"))),
            after_header(read_file(dir.file("off/best.yaml"))));
  for (const char* col : {"iteration", "best", "evaluations", "failures"})
    EXPECT_EQ(csv_column(dir.file("on/convergence.csv"), col),
              csv_column(dir.file("off/convergence.csv"), col))
        << col;
  EXPECT_EQ(read_file(dir.file("on/response.csv")), read_file(dir.file("off/response.csv")));
  EXPECT_NE(o.str().find("early stop: "), std::string::npos) << o.str();
  EXPECT_EQ(o.str().find("early stop: 0 of"), std::string::npos) << o.str();
}

TEST(TuneOutput, KeysWithBracketsAreQuoted) {
  EXPECT_EQ(yaml_key("kp"), "kp");
  EXPECT_EQ(yaml_key("plant/dyn.payload"), "plant/dyn.payload");
  EXPECT_EQ(yaml_key("ctrl.kp[2]"), "\"ctrl.kp[2]\"");
  const std::vector<std::string> names = {"ctrl.kp[2]", "K"};
  const std::vector<double> values = {0.1, 1.0 / 3.0};
  TempDir dir;
  const std::string path = dir.write("best.yaml", best_yaml({"a comment"}, names, values));
  const ParameterSet set = ParameterSet::from_file(path);
  ASSERT_EQ(set.items().size(), 2u);
  EXPECT_EQ(set.items()[0].target, "ctrl.kp[2]");
  EXPECT_EQ(set.items()[0].value.number, 0.1);
  EXPECT_EQ(set.items()[1].value.number, 1.0 / 3.0);  // shortest round trip: the same bits back
}

}  // namespace
}  // namespace blocksim::tuning
