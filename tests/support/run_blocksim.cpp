#include "tests/support/run_blocksim.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

extern char** environ;

namespace blocksim::testing {

Process::Process(const std::string& program, const std::vector<std::string>& args,
                 const ProcessOptions& options) {
  const std::string out = io_.file("stdout"), err = io_.file("stderr");
  std::vector<std::string> argv_s = {program};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  // The environment is prepared before fork: the child only calls async-signal-safe functions.
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e) {
    const std::string var = *e;
    bool replaced = false;
    for (const auto& [name, value] : options.env) replaced = replaced || var.rfind(name + "=", 0) == 0;
    if (!replaced) env_s.push_back(var);
  }
  for (const auto& [name, value] : options.env) env_s.push_back(name + "=" + value);
  std::vector<char*> envp;
  for (auto& s : env_s) envp.push_back(s.data());
  envp.push_back(nullptr);
  const char* cwd = options.cwd.empty() ? nullptr : options.cwd.c_str();
  const unsigned timeout = options.timeout_seconds;

  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fo < 0 || fe < 0 || ::dup2(fo, 1) < 0 || ::dup2(fe, 2) < 0) ::_exit(127);
    if (cwd && ::chdir(cwd) != 0) ::_exit(127);
    if (timeout > 0) ::alarm(timeout);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
}

Process::~Process() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int st = 0;
  while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
  }
}

ProcessResult Process::wait() {
  if (pid_ <= 0) throw std::logic_error("Process::wait: no process to wait for");
  int st = 0;
  while (::waitpid(pid_, &st, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  }
  pid_ = -1;
  ProcessResult r;
  if (WIFEXITED(st)) r.status = WEXITSTATUS(st);
  if (WIFSIGNALED(st)) r.signal = WTERMSIG(st);
  r.out = read_file(io_.file("stdout"));
  r.err = read_file(io_.file("stderr"));
  return r;
}

ProcessResult run_program(const std::string& program, const std::vector<std::string>& args,
                          const ProcessOptions& options) {
  return Process(program, args, options).wait();
}

bool have_command(const std::string& name) {
  return run_program("/bin/sh", {"-c", "command -v '" + name + "'"}).status == 0;
}

ProcessResult run_blocksim(const std::vector<std::string>& args, const ProcessOptions& options) {
  return run_program(BLOCKSIM_BINARY, args, options);
}

}  // namespace blocksim::testing
