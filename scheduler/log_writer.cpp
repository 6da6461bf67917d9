// The free functions of log_writer.hpp and make_log_writer: CSV is csv_log_writer.cpp, MAT and HDF5 are
// mat_log_writer.cpp and h5_log_writer.cpp.
#include "scheduler/log_writer.hpp"

#include <filesystem>

#include "scheduler/csv_log_writer.hpp"
#include "scheduler/h5_log_writer.hpp"
#include "scheduler/mat_log_writer.hpp"

namespace blocksim {

std::optional<LogFormat> parse_log_format(const std::string& name) {
  if (name == "csv") return LogFormat::Csv;
  if (name == "mat") return LogFormat::Mat;
  if (name == "h5") return LogFormat::H5;
  return std::nullopt;
}

const char* log_format_name(LogFormat format) {
  switch (format) {
    case LogFormat::Csv:
      return "csv";
    case LogFormat::Mat:
      return "mat";
    case LogFormat::H5:
      return "h5";
  }
  return "csv";
}

std::string log_file_name(const std::string& file, LogFormat format) {
  return std::filesystem::path(file).replace_extension(std::string(".") + log_format_name(format)).string();
}

std::unique_ptr<LogWriter> make_log_writer(LogFormat format) {
  switch (format) {
    case LogFormat::Mat:
      return make_mat_log_writer();
    case LogFormat::H5:
      return make_h5_log_writer();
    case LogFormat::Csv:
      break;
  }
  return std::make_unique<CsvLogWriter>();
}

}  // namespace blocksim
