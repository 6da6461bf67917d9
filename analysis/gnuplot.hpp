#pragma once
// Runs gnuplot as a child process on a script (written to a temporary file, so gnuplot reads it in batch mode
// and stops with a non-zero status at the first error). Its messages are captured for the caller to report.
#include <string>

namespace blocksim::analysis {

struct GnuplotRun {
  enum class Status { Ok, NotFound, Failed };
  Status status = Status::Ok;
  int exit_code = 0;     // gnuplot's exit status (Failed), or the signal number + 128
  std::string messages;  // what gnuplot wrote to stdout/stderr
};

// `program` is looked up on PATH. Throws std::runtime_error only for local failures (no temporary file).
GnuplotRun run_gnuplot(const std::string& script, const std::string& program = "gnuplot");

}  // namespace blocksim::analysis
