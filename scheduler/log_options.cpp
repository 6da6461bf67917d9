#include "scheduler/log_options.hpp"

#include <filesystem>

#include "scheduler/h5_log_writer.hpp"

namespace blocksim {

void make_log_folder(const std::string& path) {
  const std::filesystem::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot write '" + path + "': " + ec.message());
}

LogFormat require_log_format(const std::string& name, const SourceLoc& loc) {
  if (const auto format = parse_log_format(name)) return *format;
  InputError err(loc, "unknown log format '" + name + "' (csv, mat or h5)");
  const std::string guess = closest_match(name, {"csv", "mat", "h5"});
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  throw err;
}

std::unique_ptr<LogWriter> make_log_writer(LogFormat format, const LogOptions& options) {
  switch (format) {
    case LogFormat::Mat:
      return make_mat_log_writer(options.mat_version, options.compression);
    case LogFormat::H5:
      return make_h5_log_writer(options.compression);
    case LogFormat::Csv:
      break;
  }
  return make_log_writer(format);
}

}  // namespace blocksim
