#pragma once
// What the scope log format tests share: a diagram whose scopes log awkward doubles, a run of it written in
// each format, rows for driving a LogWriter directly, and Debian's python3 (h5py, scipy) as the reference.
#include <string>
#include <vector>

#include "scheduler/log_options.hpp"
#include "tests/support/run_python.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim::testing {

// Two scopes, one of a vector signal with labels that CSV must quote, one named by its signals, logging
// values whose shortest forms are long (sines, thirds) and subnormal ones. (No negative zero: the CSV writes
// it as 0, so the CSV could not be the reference for it; awkward_rows has one, for the binary formats.)
extern const char* const kLogDiagram;

// Runs kLogDiagram once and writes its scopes to DIR/<format>/ in `format` (`options` for the binary ones).
void write_log_run(const TempDir& dir, LogFormat format, const LogOptions& options = {});

// `n` rows of t followed by `width` values: every awkward double we know (-0, subnormals, the extremes,
// 0.1, thirds), row-major as LogWriter::append takes them.
std::vector<double> awkward_rows(size_t n, size_t width);

}  // namespace blocksim::testing
