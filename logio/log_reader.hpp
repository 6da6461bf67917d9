#pragma once
// Reading a scope log of any format into the one table type (util/csv_table.hpp): `metrics`, `plot`, the
// study and `convert` call this. The format follows the extension, a trailing ".partial" ignored (a failed or
// killed run's log): .mat (v5 or v7.3, through matio), .h5 (HDF5), anything else CSV. A binary log's table
// has the columns t, then its labels. Every problem is an InputError at FILE.
#include <string>

#include "logio/log_format.hpp"
#include "util/csv_table.hpp"

namespace blocksim {

Table read_log_table(const std::string& path, const CsvOptions& options);
inline Table read_log_table(const std::string& path, FirstColumn first = FirstColumn::Time) {
  return read_log_table(path, csv_options(first));
}

// The binary readers, for callers that know the format. `scope` receives the name of the scope (the group or
// the MATLAB variable's blockName).
Table read_h5_log(const std::string& path, std::string* scope = nullptr);
Table read_mat_log(const std::string& path, std::string* scope = nullptr);

}  // namespace blocksim
