#include "scheduler/log_writer.hpp"

#include <filesystem>
#include <stdexcept>

#include "scheduler/csv_log_writer.hpp"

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
    case LogFormat::Csv:
      return std::make_unique<CsvLogWriter>();
    case LogFormat::Mat:
    case LogFormat::H5:
      break;
  }
  throw std::runtime_error("this build has no MAT/HDF5 support (install libmatio-dev / libhdf5-dev)");
}

}  // namespace blocksim
