#pragma once
// The h5 scope log (README, "Scopes"): an HDF5 file with one group named after the scope, holding `t` (N) and
// `values` (N x width, its column names in the attribute `labels`), both chunked and extended as rows come.
// The file is flushed after every chunk, so a run that is killed leaves FILE.h5.partial readable up to the
// last flushed chunk.
#include <memory>

#include "scheduler/log_writer.hpp"

namespace blocksim {

// `compression`: 0 (none) or a deflate level 1..9.
std::unique_ptr<LogWriter> make_h5_log_writer(int compression = 0);

}  // namespace blocksim
