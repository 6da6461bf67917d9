#include "apps/cli_common.hpp"

#include <CLI/CLI.hpp>
#include <csignal>
#include <filesystem>
#include <iostream>

#include "scheduler/solver.hpp"
#include "util/input_error.hpp"

namespace blocksim::apps {

void add_threads_option(CLI::App& cmd, unsigned& threads) {
  cmd.add_option("--threads", threads, "Worker threads (default: all cores)")->check(CLI::Range(0u, 1024u));
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << e.formatted() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

ParameterSet overrides_of(const DiagramArgs& args) {
  ParameterSet set;
  if (!args.params_file.empty()) set = ParameterSet::from_file(args.params_file);
  set.append(ParameterSet::from_set_args(args.sets));  // --set wins over --params
  return set;
}

SolverSpec solver_with(const Diagram& d, const SolverArgs& args) {
  SolverSpec s = d.solver();
  const SourceLoc cli{"<command line>", 0, 0};
  if (args.t_end) s.t_end = *args.t_end, s.locs["t_end"] = cli;
  if (args.dt) s.dt = *args.dt, s.locs["dt"] = cli;
  if (!args.method.empty()) {
    require_solver(args.method, cli);
    s.method = args.method;
  }
  return s;
}

std::string exe_dir() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.parent_path().string();
}

std::string output_dir(const std::string& out, const std::string& diagram_name) {
  return out.empty() ? "out/" + diagram_name : out;
}

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  g_stop.store(true);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop.store(false);
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const std::atomic<bool>& StopSignals::flag() const {
  return g_stop;
}

int StopSignals::signal() const {
  return static_cast<int>(g_signal);
}

}  // namespace blocksim::apps
