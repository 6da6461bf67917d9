#pragma once
// The three formats of a scope log (README, "Scopes"): their names and the extensions that say them.
#include <optional>
#include <string>

namespace blocksim {

enum class LogFormat { Csv, Mat, H5 };

// "csv", "mat", "h5" (the `format:` of a scope, `--log-format`); nullopt for anything else.
std::optional<LogFormat> parse_log_format(const std::string& name);
const char* log_format_name(LogFormat format);
// The file name a scope of this format writes: FILE with its extension replaced by the format's (.csv, .mat,
// .h5).
std::string log_file_name(const std::string& file, LogFormat format);
// The format a log file's name says it has (a trailing ".partial" ignored): .mat, .h5, anything else CSV.
LogFormat log_format_of(const std::string& path);

}  // namespace blocksim
