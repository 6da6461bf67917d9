#pragma once
// Writes a run's scope logs as CSV (README, "Scopes"). Each file is written to FILE.partial and renamed
// to FILE only when the run succeeded, so an existing file is replaced only by a complete one; a failed run
// leaves FILE.partial, valid CSV up to its last complete row.
#include <string>
#include <vector>

#include "scheduler/context.hpp"

namespace blocksim {

struct WrittenScope {
  std::string path;  // final path (or the .partial one for a failed run)
  size_t rows = 0;
  std::vector<std::string> labels;
  std::vector<double> last;  // final values, one per label
};

// Throws std::runtime_error when a file cannot be written. A log that the run streamed
// (RunOptions::stream_dir, which must be `out_dir`) is already in its FILE.partial: only the rename is left.
std::vector<WrittenScope> write_scopes(const Context& ctx, const std::string& out_dir, bool run_ok);

// `blocksim run --log-format`: every log whose scope names no `format:` of its own takes `format`, and the
// extension of its file follows.
void use_log_format(Context& ctx, LogFormat format);

// One CSV file from a log (used by write_scopes and by tools that keep logs in memory).
void write_csv(const ScopeLog& log, const std::string& path);
// One file from a log in its format (write_csv for CSV, its LogWriter otherwise); `name` is the scope's.
void write_log(const ScopeLog& log, const std::string& name, const std::string& path);

}  // namespace blocksim
