#include "analysis/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace blocksim::analysis {

namespace {
// Removes the temporary script however run_gnuplot leaves.
struct TempFile {
  std::string path;
  ~TempFile() {
    if (!path.empty()) ::unlink(path.c_str());
  }
};

void write_all(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error(std::string("cannot write the gnuplot script: ") + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}
}  // namespace

GnuplotRun run_gnuplot(const std::string& script, const std::string& program) {
  std::string pattern = (std::filesystem::temp_directory_path() / "blocksim-plot-XXXXXX.gp").string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemps(name.data(), 3);
  if (fd < 0)
    throw std::runtime_error(std::string("cannot create a temporary file: ") + std::strerror(errno));
  TempFile temp{name.data()};
  try {
    write_all(fd, script);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);

  int pipe_fd[2];
  if (::pipe2(pipe_fd, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[1]);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);

  std::vector<char*> argv{const_cast<char*>(program.c_str()), const_cast<char*>(temp.path.c_str()), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fd[1]);

  GnuplotRun run;
  if (rc != 0) {
    ::close(pipe_fd[0]);
    run.status = GnuplotRun::Status::NotFound;
    run.messages = std::strerror(rc);
    return run;
  }
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(pipe_fd[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    run.messages.append(buf, static_cast<size_t>(n));
  }
  ::close(pipe_fd[0]);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(wstatus)) {
    run.exit_code = WEXITSTATUS(wstatus);
    // posix_spawnp may report a failed exec as the child exiting with 127.
    if (run.exit_code == 127 && run.messages.empty())
      run.status = GnuplotRun::Status::NotFound;
    else if (run.exit_code != 0)
      run.status = GnuplotRun::Status::Failed;
  } else {
    run.exit_code = 128 + (WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : 0);
    run.status = GnuplotRun::Status::Failed;
  }
  return run;
}

}  // namespace blocksim::analysis
