#pragma once
// What a binary scope log needs beyond its format: the MAT-file version and the compression (a scope's
// `mat_version:` and `compression:`, README "Scopes"). Kept apart from log_writer.hpp so that the CSV writer
// knows nothing of them.
#include <memory>

#include "scheduler/log_writer.hpp"
#include "scheduler/mat_log_writer.hpp"
#include "util/input_error.hpp"

namespace blocksim {

struct LogOptions {
  MatVersion mat_version = MatVersion::V73;
  int compression = 0;  // deflate level 0..9 (h5, mat)
};

// parse_log_format, or an InputError at `loc` with "did you mean" (a scope's `format:`, `--log-format`, `--to`).
LogFormat require_log_format(const std::string& name, const SourceLoc& loc);

// Creates the folder of a log file; throws std::runtime_error("cannot write 'PATH': …") when it cannot.
void make_log_folder(const std::string& path);

// make_log_writer(format) for CSV; the MAT and HDF5 writers with these options.
std::unique_ptr<LogWriter> make_log_writer(LogFormat format, const LogOptions& options);

}  // namespace blocksim
