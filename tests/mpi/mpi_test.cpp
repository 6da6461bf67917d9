// blocksim tune and sweep on MPI ranks (mpirun --oversubscribe): the same bytes as one process for 2 and 3
// ranks, for ranks x threads, and for more ranks than particles; a rank killed with SIGKILL ends the job with
// a message naming it and the last complete iteration, the checkpoint intact, and --resume (one process or
// several) finishes to the bytes of an uninterrupted run; SIGTERM to rank 0 stops after the iteration.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "tests/mpi/mpi_helpers.hpp"
#include "tests/tuning/tune_helpers.hpp"

namespace blocksim::testing {
namespace {

#define REQUIRE_MPIRUN()                                                                               \
  if (mpirun_path().empty())                                                                           \
  GTEST_SKIP() << "mpirun not found: install openmpi-bin (scripts/setup-deps.sh does) to run the MPI " \
                  "tests"

// convergence.csv without its last column (seconds: wall time, which differs from run to run).
std::string without_seconds(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// What must be byte-identical between two tunings into `a` and `b`.
void expect_same_tuning(const std::string& a, const std::string& b) {
  const std::string conv = read_file(a + "/convergence.csv");
  ASSERT_FALSE(conv.empty()) << a;
  ASSERT_EQ(conv.substr(0, conv.find('\n')), "iteration,best,mean,worst,evaluations,failures,seconds");
  EXPECT_EQ(read_file(a + "/best.yaml"), read_file(b + "/best.yaml"));
  EXPECT_EQ(without_seconds(conv), without_seconds(read_file(b + "/convergence.csv")));
  const std::string scope = read_file(a + "/response.csv");  // the best run's scope
  EXPECT_FALSE(scope.empty());
  EXPECT_EQ(scope, read_file(b + "/response.csv"));
}

struct TuneCase {
  TempDir dir;
  std::string spec;
  explicit TuneCase(int particles = 6, int iterations = 12, double dt = 0.005) {
    dir.write("pd.yaml", pd_diagram(dt));
    // mse: the objective with a lower bound, so runs stop early against the bounds rank 0 sends along.
    spec = dir.write("tune.yaml", pd_spec("pd.yaml", particles, iterations, 3, "", "mse"));
  }
  std::string out(const std::string& name) const { return dir.file(name); }
  std::vector<std::string> args(const std::string& name, int threads) const {
    return {"tune", spec, "--out", out(name), "--threads", std::to_string(threads), "--no-plot"};
  }
};

TEST(MpiTune, TwoAndThreeRanksAndRanksTimesThreadsGiveTheBytesOfOneProcess) {
  REQUIRE_MPIRUN();
  const TuneCase c;
  const ProcessResult one = run_blocksim(c.args("one", 1));
  ASSERT_EQ(one.status, 0) << one.err;
  for (const auto& [ranks, threads] : {std::pair{2, 1}, std::pair{3, 1}, std::pair{2, 2}}) {
    const std::string name = "np" + std::to_string(ranks) + "x" + std::to_string(threads);
    const ProcessResult r = run_mpi(ranks, c.args(name, threads));
    ASSERT_EQ(r.status, 0) << name << "\n" << r.err;
    // The work really went over the ranks: the summary counts their threads.
    EXPECT_NE(r.out.find("on " + std::to_string(ranks * threads) + " threads over " + std::to_string(ranks) +
                         " ranks"),
              std::string::npos)
        << r.out;
    expect_same_tuning(c.out("one"), c.out(name));
    // The early-stop counts add up the other ranks' runs: the same as one process's.
    EXPECT_EQ(line_with(r.out, "early stop:"), line_with(one.out, "early stop:")) << r.out;
    EXPECT_EQ(line_with(one.out, "early stop:").rfind("early stop: ", 0), 0u) << one.out;
    EXPECT_EQ(line_with(one.out, "early stop: 0 of"), "") << "no run stopped early: bounds untested";
    // Progress comes from rank 0 only: one line for the last iteration.
    std::size_t n = 0;
    for (std::size_t at = r.err.find("tune 12/12:"); at != std::string::npos;
         at = r.err.find("tune 12/12:", at + 1))
      ++n;
    EXPECT_EQ(n, 1u) << r.err;
  }
}

TEST(MpiTune, MoreRanksThanParticles) {
  REQUIRE_MPIRUN();
  const TuneCase c(2, 6);
  const ProcessResult one = run_blocksim(c.args("one", 1));
  ASSERT_EQ(one.status, 0) << one.err;
  const ProcessResult r = run_mpi(4, c.args("np4", 2));  // 8 threads for 2 particles
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_tuning(c.out("one"), c.out("np4"));
}

TEST(MpiSweep, TwoAndThreeRanksWriteTheCsvOfOneProcess) {
  REQUIRE_MPIRUN();
  TempDir dir;
  // Rows that are ok, undefined (never reaches 90 %) and failed (overflow), so error texts travel too.
  dir.write("d.yaml", unstable_diagram());
  const std::string grid =
      dir.write("grid.yaml",
                "diagram: d.yaml\n"
                "objective:\n  terms: [{metric: rise_time, scope: scope, columns: [x], ref: 1}]\n"
                "sweep: {grid: {a: [-2, -1, 0.05, 0.1, 0.2, 0.5, 1, 2, 50, 300, 500]}}\n");
  dir.write("pd.yaml", pd_diagram());
  const std::string mc =
      dir.write("mc.yaml",
                "diagram: pd.yaml\n"
                "objective:\n  terms: [{metric: ise, scope: scope, columns: [x], ref: [r]}]\n"
                "sweep: {samples: 23, seed: 5, ranges: {kp: [1, 25], kd: [0.5, 20]}}\n");
  for (const std::string& spec : {grid, mc}) {
    const std::string one = dir.file("one"), csv = "/sweep.csv";
    const ProcessResult r1 = run_blocksim({"sweep", spec, "--out", one, "--threads", "1"});
    ASSERT_EQ(r1.status, 0) << r1.err;
    const std::string ref = read_file(one + csv);
    if (spec == grid) {
      EXPECT_NE(ref.find(",failed,"), std::string::npos) << ref;
      EXPECT_NE(ref.find(",undefined,"), std::string::npos) << ref;
    }
    for (const int ranks : {2, 3}) {
      const std::string out = dir.file("np" + std::to_string(ranks));
      const ProcessResult r = run_mpi(ranks, {"sweep", spec, "--out", out, "--threads", "1"});
      ASSERT_EQ(r.status, 0) << r.err;
      EXPECT_NE(r.out.find("over " + std::to_string(ranks) + " ranks"), std::string::npos) << r.out;
      EXPECT_EQ(read_file(out + csv), ref) << spec << " on " << ranks << " ranks";
    }
  }
}

// PD runs at dt = 0.5 ms so that an iteration takes tens of milliseconds: time to kill a rank in the middle.
constexpr int kIterations = 40;

// Starts `mpirun -np ranks blocksim tune`, waits for the checkpoint to reach `at` iterations, sends `sig` to
// rank `victim`'s process.
ProcessResult interrupt(const TuneCase& c, const std::string& name, int ranks, long at, int victim, int sig) {
  Process job(mpirun_path(), mpirun_args(ranks, c.args(name, 1)), mpi_options());
  const std::string ckpt = c.out(name) + "/checkpoint.txt";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  pid_t pid = -1;
  while (std::chrono::steady_clock::now() < deadline &&
         ((pid = rank_pid(job.pid(), victim)) < 0 || checkpoint_iteration(ckpt) < at))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_GT(pid, 0) << "no process of rank " << victim;
  if (pid > 0) ::kill(pid, sig);
  return job.wait();
}

TEST(MpiTune, KilledRankEndsTheJobNamingItAndResumeOnOneProcessGivesTheSameBytes) {
  REQUIRE_MPIRUN();
  const TuneCase c(10, kIterations, 0.0005);
  const ProcessResult ref = run_blocksim(c.args("ref", 2));
  ASSERT_EQ(ref.status, 0) << ref.err;

  const ProcessResult killed = interrupt(c, "killed", 3, 5, 1, SIGKILL);
  EXPECT_NE(killed.status, 0) << killed.err;
  const long reached = checkpoint_iteration(c.out("killed") + "/checkpoint.txt");
  ASSERT_GE(reached, 5) << killed.err;
  ASSERT_LT(reached, kIterations) << "the job finished before the rank was killed";
  EXPECT_NE(killed.err.find("error: rank 1 of 3 stopped answering"), std::string::npos) << killed.err;
  EXPECT_NE(killed.err.find("note: the last complete iteration is " + std::to_string(reached) +
                            " of 40, saved in " + c.out("killed") +
                            "/checkpoint.txt (intact): continue with --resume"),
            std::string::npos)
      << killed.err;

  const ProcessResult fin = run_blocksim({"tune", c.spec, "--out", c.out("killed"), "--resume", "--no-plot"});
  ASSERT_EQ(fin.status, 0) << fin.err;
  EXPECT_NE(fin.err.find("resuming"), std::string::npos) << fin.err;
  expect_same_tuning(c.out("ref"), c.out("killed"));
}

TEST(MpiTune, SigtermToRankZeroStopsAfterTheIterationAndResumeOnTwoRanksGivesTheSameBytes) {
  REQUIRE_MPIRUN();
  const TuneCase c(10, kIterations, 0.0005);
  const ProcessResult ref = run_blocksim(c.args("ref", 1));
  ASSERT_EQ(ref.status, 0) << ref.err;

  const ProcessResult stopped = interrupt(c, "stopped", 3, 3, 0, SIGTERM);
  const long reached = checkpoint_iteration(c.out("stopped") + "/checkpoint.txt");
  ASSERT_LT(reached, kIterations) << "the job finished before it was stopped";
  EXPECT_EQ(stopped.status, 128 + SIGTERM) << stopped.err;  // rank 0's status, passed on by mpirun
  EXPECT_NE(stopped.err.find("interrupted after iteration " + std::to_string(reached) + " of 40"),
            std::string::npos)
      << stopped.err;
  EXPECT_EQ(stopped.err.find("stopped answering"), std::string::npos) << stopped.err;

  const ProcessResult fin =
      run_mpi(2, {"tune", c.spec, "--out", c.out("stopped"), "--resume", "--no-plot", "--threads", "1"});
  ASSERT_EQ(fin.status, 0) << fin.err;
  expect_same_tuning(c.out("ref"), c.out("stopped"));
}

TEST(MpiCommands, OnlyTuneAndSweepRunOnSeveralRanks) {
  REQUIRE_MPIRUN();
  TempDir dir;
  const std::string d = dir.write("pd.yaml", pd_diagram());
  const ProcessResult r = run_mpi(2, {"run", d, "--out", dir.file("run")});
  EXPECT_NE(r.status, 0);
  const std::string msg = "error: only `blocksim tune` and `blocksim sweep` run on several MPI ranks";
  const std::size_t first = r.err.find(msg);
  EXPECT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(msg, first + 1), std::string::npos) << "said by more than rank 0:\n" << r.err;
}

TEST(MpiTune, ABadSpecIsReportedOnceByRankZeroWithExitStatus2) {
  REQUIRE_MPIRUN();
  TempDir dir;
  dir.write("pd.yaml", pd_diagram());
  const std::string bad =
      dir.write("bad.yaml",
                "diagram: pd.yaml\ntunables: [{name: kq, lower: 0, upper: 1}]\n"
                "objective: {terms: [{metric: ise, scope: scope, columns: [x], ref: 1}]}\n");
  const ProcessResult r = run_mpi(3, {"tune", bad, "--out", dir.file("out")});
  EXPECT_EQ(r.status, 2) << r.err;
  const std::string msg = bad + ":2:19: error: diagram 'pd_mass' has no parameter 'kq'";
  const std::size_t first = r.err.find(msg);
  EXPECT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(msg, first + 1), std::string::npos) << r.err;
}

}  // namespace
}  // namespace blocksim::testing
