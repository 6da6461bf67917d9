// Interrupting a real `blocksim tune` process (SIGKILL at two points, SIGINT once) and resuming it ends with
// exactly the result of an uninterrupted run; the command's exit statuses.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tests/support/run_blocksim.hpp"
#include "tests/tuning/tune_helpers.hpp"

namespace blocksim::testing {
namespace {

constexpr int kIterations = 40;

// Whether the child is still running (an exited child is left to Process::wait to reap).
bool running(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
}

// PD runs at dt = 0.5 ms (20000 rk4 steps) so that an iteration takes tens of milliseconds: time to kill the
// process between two checkpoints, well before it finishes.
struct ResumeCase {
  TempDir dir;
  std::string spec;
  ResumeCase() {
    dir.write("pd.yaml", pd_diagram(0.0005));
    spec = dir.write("tune.yaml", pd_spec("pd.yaml", 10, kIterations, 5));
  }
  std::string out(const std::string& name) const { return dir.file(name); }
  std::string ckpt(const std::string& name) const { return dir.file(name) + "/checkpoint.txt"; }

  // Starts a tuning and waits for its checkpoint to reach `at` iterations, then sends `sig`.
  ProcessResult interrupt(const std::string& name, long at, int sig, bool resume) const {
    std::vector<std::string> args = {"tune", spec, "--out", out(name), "--threads", "1", "--no-plot"};
    if (resume) args.push_back("--resume");
    Process child = spawn_blocksim(args);
    const pid_t pid = child.pid();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    while (checkpoint_iteration(ckpt(name)) < at && std::chrono::steady_clock::now() < deadline &&
           running(pid))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ::kill(pid, sig);
    return child.wait();
  }

  void expect_same_result(const std::string& a, const std::string& b) const {
    EXPECT_EQ(read_file(out(a) + "/best.yaml"), read_file(out(b) + "/best.yaml"));
    for (const char* col : {"iteration", "best", "mean", "worst", "evaluations", "failures"})
      EXPECT_EQ(csv_column(out(a) + "/convergence.csv", col), csv_column(out(b) + "/convergence.csv", col))
          << col;
  }
};

TEST(TuneResume, KilledTwiceWithSigkillThenResumedEndsLikeAnUninterruptedRun) {
  const ResumeCase c;
  const ProcessResult ref =
      run_blocksim({"tune", c.spec, "--out", c.out("ref"), "--threads", "2", "--no-plot", "-q"});
  ASSERT_EQ(ref.status, 0) << ref.err;

  for (const long at : {5L, 20L}) {
    const ProcessResult e = c.interrupt("killed", at, SIGKILL, at != 5);
    ASSERT_EQ(e.signal, SIGKILL) << "the run ended before it was killed (status " << e.status
                                 << "): " << e.err;
    const long reached = checkpoint_iteration(c.ckpt("killed"));
    EXPECT_GE(reached, at);
    EXPECT_LT(reached, kIterations);
  }
  const ProcessResult fin = run_blocksim({"tune", c.spec, "--out", c.out("killed"), "--resume", "--no-plot"});
  ASSERT_EQ(fin.status, 0) << fin.err;
  EXPECT_NE(fin.err.find("resuming"), std::string::npos) << fin.err;
  EXPECT_EQ(checkpoint_iteration(c.ckpt("killed")), kIterations);
  c.expect_same_result("killed", "ref");
}

TEST(TuneResume, SigintStopsAfterTheCurrentIterationAndResumesExactly) {
  const ResumeCase c;
  const ProcessResult ref =
      run_blocksim({"tune", c.spec, "--out", c.out("ref"), "--threads", "1", "--no-plot", "-q"});
  ASSERT_EQ(ref.status, 0) << ref.err;

  const ProcessResult e = c.interrupt("stopped", 3, SIGINT, false);
  ASSERT_EQ(e.signal, 0) << "SIGINT killed the process instead of stopping it";
  EXPECT_EQ(e.status, 128 + SIGINT) << e.err;
  const long reached = checkpoint_iteration(c.ckpt("stopped"));
  EXPECT_LT(reached, kIterations);
  EXPECT_NE(e.err.find("interrupted after iteration " + std::to_string(reached) + " of 40"),
            std::string::npos)
      << e.err;
  // The interrupted run leaves what it has: the history so far and the best point so far.
  EXPECT_EQ(csv_column(c.out("stopped") + "/convergence.csv", "iteration").size(),
            static_cast<std::size_t>(reached));

  const ProcessResult fin = run_blocksim(
      {"tune", c.spec, "--out", c.out("stopped"), "--resume", "--no-plot", "-q", "--threads", "2"});
  ASSERT_EQ(fin.status, 0) << fin.err;
  c.expect_same_result("stopped", "ref");
}

TEST(TuneCommand, ConvergencePictureThroughGnuplotOrANoteWithoutIt) {
  TempDir dir;
  const std::string spec = write_pd_tuning(dir, 4, 3);
  const ProcessResult with = run_blocksim({"tune", spec, "--out", dir.file("with"), "--threads", "1"});
  ASSERT_EQ(with.status, 0) << with.err;
  const std::string png = read_file(dir.file("with/convergence.png"));
  ASSERT_GE(png.size(), 8u) << with.err;  // (gnuplot-nox is a project dependency)
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_NE(with.out.find("convergence.png"), std::string::npos) << with.out;

  const ProcessResult without = run_blocksim({"tune", spec, "--out", dir.file("without"), "--threads", "1"},
                                             ProcessOptions().set_env("PATH", "/nonexistent"));
  EXPECT_EQ(without.status, 0) << without.err;
  EXPECT_NE(without.err.find("note: gnuplot not found, convergence.png skipped"), std::string::npos)
      << without.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("without/convergence.png")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("without/best.yaml")));
}

TEST(TuneCommand, ExitStatuses) {
  TempDir dir;
  const std::string spec = write_pd_tuning(dir, 4, 3);
  const std::string out = dir.file("out");

  const ProcessResult ok = run_blocksim({"tune", spec, "--out", out, "--threads", "1"});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("best objective "), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("evaluations 12, failed 0"), std::string::npos) << ok.out;
  EXPECT_NE(ok.err.find("tune 3/3: best"), std::string::npos) << ok.err;  // plain progress lines (not a tty)

  // best.yaml is usable as --params of blocksim run.
  const ProcessResult run =
      run_blocksim({"run", dir.file("pd.yaml"), "--params", out + "/best.yaml", "--out", dir.file("run")});
  EXPECT_EQ(run.status, 0) << run.err;

  // A bad spec: exit 2 with the located error.
  const std::string bad =
      dir.write("bad.yaml",
                "diagram: pd.yaml\ntunables: [{name: kq, lower: 0, upper: 1}]\n"
                "objective: {terms: [{metric: ise, scope: scope, columns: [x], ref: 1}]}\n");
  const ProcessResult e2 = run_blocksim({"tune", bad, "--out", dir.file("bad")});
  EXPECT_EQ(e2.status, 2);
  EXPECT_EQ(e2.err, bad + ":2:19: error: diagram 'pd_mass' has no parameter 'kq'\n" + bad +
                        ":2:19: note: did you mean 'kp'?\n");

  // A corrupt checkpoint: exit 2, and the checkpoint is left alone.
  std::ofstream(out + "/checkpoint.txt", std::ios::trunc) << "blocksim-pso-checkpoint 1\nfingerprint 12\n";
  const ProcessResult corrupt = run_blocksim({"tune", spec, "--out", out, "--resume"});
  EXPECT_EQ(corrupt.status, 2);
  EXPECT_EQ(corrupt.err.rfind("error: cannot resume: " + out + "/checkpoint.txt:", 0), 0u) << corrupt.err;
  EXPECT_EQ(read_file(out + "/checkpoint.txt"), "blocksim-pso-checkpoint 1\nfingerprint 12\n");

  // A checkpoint whose iteration count is past the run's (here a huge one, which the reader used to reserve
  // that much history for, and ended in std::length_error): exit 2 at its line, the checkpoint left alone.
  run_blocksim({"tune", spec, "--out", out, "--threads", "1", "-q"});
  std::string text = read_file(out + "/checkpoint.txt");
  const auto at = text.find("state iteration 3\n");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 17, "state iteration 18446744073709551615");
  std::ofstream(out + "/checkpoint.txt", std::ios::trunc) << text;
  const ProcessResult past = run_blocksim({"tune", spec, "--out", out, "--resume"});
  EXPECT_EQ(past.status, 2);
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  EXPECT_EQ(past.err.rfind("error: cannot resume: " + out + "/checkpoint.txt:" + std::to_string(line) +
                               ": iteration 18446744073709551615 is past the run's 3 iterations\n",
                           0),
            0u)
      << past.err;
  EXPECT_EQ(read_file(out + "/checkpoint.txt"), text);

  // A checkpoint of other settings: exit 2 naming what differs.
  run_blocksim({"tune", spec, "--out", out, "--threads", "1", "-q"});
  const ProcessResult other = run_blocksim({"tune", spec, "--out", out, "--resume", "--particles", "5"});
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("'particles 4' in the checkpoint, 'particles 5' in this run"), std::string::npos)
      << other.err;
}

}  // namespace
}  // namespace blocksim::testing
