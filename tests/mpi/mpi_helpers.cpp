#include "tests/mpi/mpi_helpers.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace blocksim::testing {

namespace fs = std::filesystem;

std::string mpirun_path() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / "mpirun";
    std::error_code ec;
    if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

ProcessOptions mpi_options() {
  ProcessOptions o = ProcessOptions()
                         .set_env("OMPI_ALLOW_RUN_AS_ROOT", "1")
                         .set_env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
                         .timeout(300);
  // Under make check-sanitize, two settings for the ranks:
  // - Open MPI's libraries keep memory until the process ends, which blocksim's LeakSanitizer suppressions
  //   name by library (tuning/mpi/cluster.cpp); naming them needs whole stacks, and those libraries have no
  //   frame pointers, so the ranks unwind the slow way (fast_unwind_on_malloc=0).
  // - Open MPI dlopens its components, whose thread-local storage glibc allocates with malloc. GCC 12's
  //   sanitizer runtime records such blocks in its __tls_get_addr interceptor and takes any block that lands
  //   16 bytes past a page boundary for glibc 2.19's layout, reading its bounds from the 16 bytes before it:
  //   where the heap puts a block there (seen on CI, never here), LeakSanitizer's tracer dies scanning that
  //   range at exit ("Tracer caught signal 11", exit 1) however the rank ended (google/sanitizers#1322).
  //   intercept_tls_get_addr=0 leaves those blocks unscanned; blocksim's own thread_locals are in the
  //   executable's static TLS, which is still scanned, and leaks are still reported.
  if (const char* s = std::getenv("BLOCKSIM_SANITIZED"); s && *s) {
    const char* asan = std::getenv("ASAN_OPTIONS");
    o.set_env("ASAN_OPTIONS", std::string(asan && *asan ? std::string(asan) + ":" : "") +
                                  "fast_unwind_on_malloc=0:intercept_tls_get_addr=0");
  }
  return o;
}

std::vector<std::string> mpirun_args(int ranks, const std::vector<std::string>& blocksim_args) {
  std::vector<std::string> args = {"--oversubscribe", "-np", std::to_string(ranks), BLOCKSIM_BINARY};
  args.insert(args.end(), blocksim_args.begin(), blocksim_args.end());
  return args;
}

ProcessResult run_mpi(int ranks, const std::vector<std::string>& blocksim_args) {
  return run_program(mpirun_path(), mpirun_args(ranks, blocksim_args), mpi_options());
}

namespace {

// The parent pid in /proc/PID/stat: the field after the parenthesised command name.
pid_t parent_of(const fs::path& stat) {
  std::ifstream in(stat);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = s.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(s.substr(close + 1));
  std::string state;
  pid_t ppid = -1;
  rest >> state >> ppid;
  return ppid;
}

}  // namespace

pid_t rank_pid(pid_t launcher, int rank) {
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    if (parent_of(entry.path() / "stat") != launcher) continue;
    std::ifstream env(entry.path() / "environ", std::ios::binary);
    for (std::string var; std::getline(env, var, '\0');)
      if (var == want) return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

std::string line_with(const std::string& text, const std::string& part) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find(part) != std::string::npos) return line;
  return "";
}

}  // namespace blocksim::testing
