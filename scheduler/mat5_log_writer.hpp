#pragma once
// The mat scope log as a MAT-file v5 (`mat_version: 5`; the layout is mat_log_writer.hpp's). A v5 variable is
// written whole and column-major, so rows cannot be appended to it as they come: they go to a spool file
// (unlinked as soon as it is open, so a killed run leaves nothing of it) and the MAT-file is written at close,
// one column at a time read back from the spool. Memory stays bounded (kSpoolRows rows) whatever the length
// of the run. Until close FILE.mat.partial is empty, which no reader takes for a MAT-file.
#include <cstddef>
#include <memory>

#include "scheduler/log_writer.hpp"

namespace blocksim {

// `compression` > 0: the variable goes into one zlib-compressed element (as MATLAB's -v7 writes it).
std::unique_ptr<LogWriter> make_mat5_log_writer(int compression);

// The writer's buffers are this many rows (of t and the values): its memory whatever the number of rows.
constexpr size_t kMat5BufferRows = 4096;

}  // namespace blocksim
