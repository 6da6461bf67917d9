#include "logio/log_format.hpp"

#include <filesystem>
#include <string_view>

namespace blocksim {

namespace {

std::string base_name(const std::string& path) {
  constexpr std::string_view partial = ".partial";
  if (path.size() > partial.size() &&
      path.compare(path.size() - partial.size(), partial.size(), partial) == 0)
    return path.substr(0, path.size() - partial.size());
  return path;
}

}  // namespace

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

LogFormat log_format_of(const std::string& path) {
  const std::string ext = std::filesystem::path(base_name(path)).extension().string();
  if (ext == ".mat") return LogFormat::Mat;
  if (ext == ".h5") return LogFormat::H5;
  return LogFormat::Csv;
}

}  // namespace blocksim
