// Checkpoints: exact round trip, resume equals the uninterrupted run, a checkpoint of another problem/options
// is refused with the differing field named, damaged files are refused, and writing is atomic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "pso_test_support.hpp"
#include "tests/support/temp_dir.hpp"
#include "tuning/pso/checkpoint.hpp"

namespace blocksim::pso {
namespace {

namespace fs = std::filesystem;
using testing::SameTrajectory;

class CheckpointTest : public ::testing::Test {
 protected:
  const blocksim::testing::TempDir tmp_;
  const fs::path dir_{tmp_.path()};
};

// Part of the box fails, so the state holds infinities (unevaluated pbest values) as well as ordinary
// numbers.
Problem awkward_problem() {
  Problem p = make_problem(test_function("rosenbrock"), 5);
  p.log_scale = {false, true, false, false, false};
  p.lower[1] = 0.01;
  p.names = {"kp", "ki", "kd", "tau\\x", "odd name\nwith newline"};
  p.objective = [](std::span<const double> x) { return x[0] > 8.0 ? std::nan("") : rosenbrock(x); };
  return p;
}

Options awkward_options() {
  Options o = Options::defaults(Variant::constriction);
  o.topology = Topology::ring;
  o.iterations = 40;
  o.seed = 12345;
  o.stall_iterations = 30;
  return o;
}

TEST_F(CheckpointTest, TextRoundTripIsExact) {
  const Problem p = awkward_problem();
  const Options o = awkward_options();
  Swarm s(p, o);
  ParallelEvaluator ev(2);
  for (int k = 0; k < 9; ++k) s.step(ev);
  std::stringstream text;
  write_checkpoint(text, p, o, s.state());
  const State back = read_checkpoint(text, p, o, "memory");
  EXPECT_TRUE(SameTrajectory(s.state(), back));
  EXPECT_EQ(back.seconds, s.state().seconds);
  for (std::size_t k = 0; k < back.history.size(); ++k)
    EXPECT_EQ(back.history[k].seconds, s.state().history[k].seconds);
  // A fresh swarm (infinite pbest values, no history) round-trips as well.
  const Swarm fresh(p, o);
  std::stringstream t2;
  write_checkpoint(t2, p, o, fresh.state());
  EXPECT_TRUE(SameTrajectory(fresh.state(), read_checkpoint(t2, p, o, "memory")));
}

TEST_F(CheckpointTest, ResumeGivesExactlyTheUninterruptedResult) {
  const Problem p = awkward_problem();
  const Options o = awkward_options();
  const State full = testing::run_to_end(p, o, 2);

  for (const std::size_t stop_at : {std::size_t{1}, std::size_t{13}, std::size_t{39}}) {
    const fs::path file = dir_ / "swarm.ckpt";
    {
      Swarm first(p, o);
      ParallelEvaluator ev(1);
      const RunResult r = run(first, ev, [&](const Swarm& sw) {
        sw.save(file);  // what `blocksim tune` does after every iteration
        return sw.state().iteration < stop_at;
      });
      ASSERT_TRUE(r.interrupted);
    }
    Swarm resumed = Swarm::resume(p, o, file);
    EXPECT_EQ(resumed.state().iteration, stop_at);
    ParallelEvaluator ev(4);  // a different thread count on purpose
    const RunResult r = run(resumed, ev);
    EXPECT_FALSE(r.interrupted);
    EXPECT_TRUE(SameTrajectory(full, resumed.state())) << "stopped after " << stop_at;
  }
}

TEST_F(CheckpointTest, CheckpointOfAnotherSpecIsRefusedNamingTheField) {
  const Problem p = awkward_problem();
  const Options o = awkward_options();
  const fs::path file = dir_ / "a.ckpt";
  Swarm(p, o).save(file);

  auto refused_for = [&](const Problem& p2, const Options& o2) -> std::string {
    try {
      Swarm::resume(p2, o2, file);
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  Options seed = o;
  seed.seed = 1;
  EXPECT_NE(refused_for(p, seed).find("key 'seed'"), std::string::npos) << refused_for(p, seed);
  Options iters = o;
  iters.iterations = 41;
  EXPECT_NE(refused_for(p, iters).find("key 'iterations'"), std::string::npos);
  Options variant = o;
  variant.variant = Variant::inertia;
  EXPECT_NE(refused_for(p, variant).find("key 'variant'"), std::string::npos);
  Problem bounds = p;
  bounds.upper[3] = 10.5;
  EXPECT_NE(refused_for(bounds, o).find("key 'upper'"), std::string::npos);
  Problem identity = p;
  identity.identity = "another diagram";
  EXPECT_NE(refused_for(identity, o).find("key 'identity'"), std::string::npos);
  Problem log = p;
  log.log_scale = {};
  EXPECT_NE(refused_for(log, o).find("key 'log'"), std::string::npos);
  EXPECT_NE(fingerprint(p, o), fingerprint(p, seed));
  EXPECT_EQ(fingerprint(p, o), fingerprint(awkward_problem(), awkward_options()));
  EXPECT_NO_THROW(Swarm::resume(p, o, file));
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The awkward problem's swarm after one step, saved to `file`: the text written.
std::string saved_after_one_step(const fs::path& file) {
  const Problem p = awkward_problem();
  const Options o = awkward_options();
  Swarm s(p, o);
  ParallelEvaluator ev(1);
  s.step(ev);
  s.save(file);
  return slurp(file);
}

void write(const fs::path& f, const std::string& text) {
  std::ofstream(f) << text;
}

TEST_F(CheckpointTest, DamagedFilesAreRefused) {
  const Problem p = awkward_problem();
  const Options o = awkward_options();
  const fs::path file = dir_ / "c.ckpt";
  const std::string text = saved_after_one_step(file);

  write(file, text.substr(0, text.size() / 2));
  EXPECT_THROW(Swarm::resume(p, o, file), CheckpointError);
  write(file, text.substr(0, text.rfind("end")));
  EXPECT_THROW(Swarm::resume(p, o, file), CheckpointError);
  write(file, "hello\n");
  EXPECT_THROW(Swarm::resume(p, o, file), CheckpointError);
  // A spec line edited by hand together with the options: the fingerprint no longer matches.
  std::string edited = text;
  edited.replace(edited.find("spec seed 12345"), 15, "spec seed 12346");
  write(file, edited);
  Options o2 = o;
  o2.seed = 12346;
  try {
    Swarm::resume(p, o2, file);
    ADD_FAILURE() << "accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("fingerprint"), std::string::npos) << e.what();
  }
  // A number mangled in the state.
  std::string mangled = text;
  const auto at = mangled.find("\nx ");
  mangled.replace(at + 3, 1, "#");
  write(file, mangled);
  EXPECT_THROW(Swarm::resume(p, o, file), CheckpointError);
  EXPECT_THROW(Swarm::resume(p, o, dir_ / "missing.ckpt"), CheckpointError);
}

// Found while writing the checkpoint fuzz target (tests/fuzz/): the reader took any iteration count, and
// reserved that much history before reading it (a huge allocation, or std::length_error past the vector's
// maximum), and positions no swarm holds. Each is refused as FILE:LINE: naming the line.
TEST_F(CheckpointTest, StatesNoSwarmHoldsAreRefusedAtTheirLine) {
  const Problem p = awkward_problem();
  const Options o = awkward_options();
  const fs::path file = dir_ / "c.ckpt";
  const std::string text = saved_after_one_step(file);
  // Replaces the first line that starts with `key` by `line` and expects the error at that line.
  const auto refused = [&](const std::string& key, const std::string& line, const std::string& message) {
    const auto at = text.find("\n" + key) + 1;
    ASSERT_NE(at, 0u) << key;
    std::string edited = text;
    edited.replace(at, text.find('\n', at) - at, line);
    write(file, edited);
    const auto line_no = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    try {
      Swarm::resume(p, o, file);
      ADD_FAILURE() << line << " accepted";
    } catch (const CheckpointError& e) {
      EXPECT_EQ(std::string(e.what()), file.string() + ":" + std::to_string(line_no) + ": " + message)
          << line;
    }
  };
  refused("state iteration ", "state iteration 18446744073709551615",
          "iteration 18446744073709551615 is past the run's 40 iterations");
  refused("state iteration ", "state iteration 41", "iteration 41 is past the run's 40 iterations");
  refused("state seconds ", "state seconds -1", "seconds must be a finite number >= 0");
  refused("state seconds ", "state seconds inf", "seconds must be a finite number >= 0");
  refused("state gbest_value ", "state gbest_value nan", "gbest_value must not be nan");
  refused("gbest ", "gbest 1 1 1 inf 1", "'gbest' values must be finite");
  refused("particle 0 ", "particle 0 nan", "a particle's best value must not be nan");
  refused("x ", "x nan 1 1 1 1", "'x' values must be finite");
  refused("v ", "v 0 0 inf 0 0", "'v' values must be finite");
  refused("p ", "p 1 1 1 1 -inf", "'p' values must be finite");
}

TEST_F(CheckpointTest, SaveReplacesAtomicallyAndLeavesNoTemporary) {
  const Problem p = awkward_problem();
  const Options o = awkward_options();
  Swarm s(p, o);
  const fs::path file = dir_ / "d.ckpt";
  s.save(file);
  ParallelEvaluator ev(1);
  s.step(ev);
  s.save(file);
  EXPECT_FALSE(fs::exists(dir_ / "d.ckpt.tmp"));
  EXPECT_EQ(Swarm::resume(p, o, file).state().iteration, 1u);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
  EXPECT_THROW(s.save(dir_ / "no_such_dir" / "x.ckpt"), CheckpointError);
}

TEST_F(CheckpointTest, FormatIsReadableText) {
  const Problem p = awkward_problem();
  Options o = awkward_options();
  o.penalty = std::numeric_limits<double>::infinity();
  std::stringstream text;
  write_checkpoint(text, p, o, Swarm(p, o).state());
  const std::string s = text.str();
  EXPECT_EQ(s.rfind("blocksim-pso-checkpoint 1\nfingerprint ", 0), 0u);
  EXPECT_NE(s.find("\nspec variant constriction\n"), std::string::npos);
  EXPECT_NE(s.find("\nspec topology ring\n"), std::string::npos);
  EXPECT_NE(s.find("\nspec penalty inf\n"), std::string::npos);
  EXPECT_NE(s.find("\nspec name 4 odd name\\nwith newline\n"), std::string::npos);
  EXPECT_NE(s.find("\nspec name 3 tau\\\\x\n"), std::string::npos);
  EXPECT_NE(s.find("\nparticle 19 inf\n"), std::string::npos);
  EXPECT_EQ(s.substr(s.size() - 4), "end\n");
}

}  // namespace
}  // namespace blocksim::pso
