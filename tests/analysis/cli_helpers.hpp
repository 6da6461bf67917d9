#pragma once
// Running the blocksim program from the command-line tests, and scratch files for them.
#include <filesystem>
#include <string>

namespace blocksim::testing {

struct CommandResult {
  int status = -1;  // exit status of the command
  std::string out, err;
};

// Runs `args` (already shell-quoted where needed) after the blocksim binary, through /bin/sh.
// `env` is prepended as shell assignments, e.g. "PATH=/nonexistent".
CommandResult run_blocksim(const std::string& args, const std::string& env = "");

// A fresh directory under the system temp dir, removed when the object goes.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag);
  ~ScratchDir();
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name,
                   const std::string& contents) const;  // writes it, returns its path

 private:
  std::filesystem::path path_;
};

std::string read_file(const std::filesystem::path& p);

}  // namespace blocksim::testing
