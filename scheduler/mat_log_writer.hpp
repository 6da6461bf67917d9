#pragma once
// The mat scope log (README, "Scopes"): a MAT-file holding one variable named after the scope, in Simulink's
// "Structure with time" layout: NAME.time (N x 1), NAME.signals.values (N x width), NAME.signals.dimensions
// (width), NAME.signals.label (1 x width cell of the column names) and NAME.blockName.
//
// v7.3 (the default) is HDF5 laid out as MATLAB lays out its v7.3 files; time and values are chunked and
// extended as rows come and the file is flushed after every chunk, so a killed run leaves FILE.mat.partial
// loadable up to the last flushed chunk. v5 (`mat_version: 5`) cannot grow a variable in place: the rows are
// spooled and the file written at close (mat5_log_writer.hpp), so a killed v5 run leaves FILE.mat.partial
// empty, which is not a MAT-file.
#include <memory>
#include <string>

#include "scheduler/log_writer.hpp"

namespace blocksim {

enum class MatVersion { V5, V73 };

// `compression`: 0 (none) or a deflate level 1..9 (v7.3; v5 compresses with zlib whenever it is above 0).
std::unique_ptr<LogWriter> make_mat_log_writer(MatVersion version = MatVersion::V73, int compression = 0);

// The MATLAB variable name of a scope: its name with every character that an identifier cannot hold
// replaced by '_' (plant/scope -> plant_scope), a leading 'x' if it does not start with a letter, at most
// 63 characters.
std::string mat_variable_name(const std::string& scope);

// The text MATLAB begins a MAT-file with: "MATLAB <version> MAT-file, Platform: …, Created on: <now> by
// blocksim" (the caller pads it to its 116 bytes).
std::string mat_file_header(const char* version);

}  // namespace blocksim
