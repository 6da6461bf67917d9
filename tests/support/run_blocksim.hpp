#pragma once
// Running the blocksim program (or another program) as a real process from a test, with its stdout, stderr
// and exit status captured. Arguments are passed as they are, with no shell in between; output goes to files
// (no pipe can fill up and block). The one way tests launch a process.
#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace blocksim::testing {

// How a program ended and what it wrote.
struct ProcessResult {
  int status = -1;  // exit status, or -1 when killed by a signal
  int signal = 0;   // the signal that ended it, 0 if it exited
  std::string out, err;
};

// Where and how the child runs: ProcessOptions().in(dir).set_env("PATH", "/nonexistent").timeout(120).
struct ProcessOptions {
  std::string cwd;                                       // the child's working folder; empty: this one's
  std::vector<std::pair<std::string, std::string>> env;  // set (or replaced) in the child's environment
  unsigned timeout_seconds = 0;  // a hang guard: SIGALRM after this long (it survives exec); 0: none

  ProcessOptions& in(std::string dir) {
    cwd = std::move(dir);
    return *this;
  }
  ProcessOptions& set_env(std::string name, std::string value) {
    env.emplace_back(std::move(name), std::move(value));
    return *this;
  }
  ProcessOptions& timeout(unsigned seconds) {
    timeout_seconds = seconds;
    return *this;
  }
};

// A program started in the background, for a test that signals it (the resume test kills `blocksim tune`).
// Its output goes to files of its own; wait() reaps it and reads them. One not waited for is killed and
// reaped when the object goes.
class Process {
 public:
  // `program` is a path (no PATH search); it gets `args` after its own name.
  Process(const std::string& program, const std::vector<std::string>& args,
          const ProcessOptions& options = {});
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  ProcessResult wait();

 private:
  TempDir io_;
  pid_t pid_ = -1;
};

// Runs `program` with `args` and waits for it.
ProcessResult run_program(const std::string& program, const std::vector<std::string>& args,
                          const ProcessOptions& options = {});

// The blocksim binary of this build (BLOCKSIM_BINARY), run and waited for, or started in the background.
ProcessResult run_blocksim(const std::vector<std::string>& args, const ProcessOptions& options = {});
inline Process spawn_blocksim(const std::vector<std::string>& args, const ProcessOptions& options = {}) {
  return Process(BLOCKSIM_BINARY, args, options);
}

// Whether `name` is a command found on PATH (gnuplot, dot), asked of /bin/sh.
bool have_command(const std::string& name);

}  // namespace blocksim::testing
