// The free functions of log_writer.hpp and make_log_writer. The CSV writer here is the smallest one over
// CsvStream (the same bytes as write_csv); the MAT and HDF5 ones are mat_log_writer.cpp and h5_log_writer.cpp.
#include "scheduler/log_writer.hpp"

#include <filesystem>

#include "scheduler/h5_log_writer.hpp"
#include "scheduler/mat_log_writer.hpp"
#include "scheduler/scope_stream.hpp"

namespace blocksim {

std::optional<LogFormat> parse_log_format(const std::string& name) {
  if (name == "csv") return LogFormat::Csv;
  if (name == "mat") return LogFormat::Mat;
  if (name == "h5") return LogFormat::H5;
  return std::nullopt;
}

const char* log_format_name(LogFormat format) {
  switch (format) {
    case LogFormat::Mat:
      return "mat";
    case LogFormat::H5:
      return "h5";
    case LogFormat::Csv:
      break;
  }
  return "csv";
}

std::string log_file_name(const std::string& file, LogFormat format) {
  return std::filesystem::path(file).replace_extension(log_format_name(format)).string();
}

namespace {

class CsvLogWriter final : public LogWriter {
 public:
  void open(const std::string& path, const std::string& /*name*/,
            const std::vector<std::string>& labels) override {
    width_ = labels.size();
    stream_.open(path, labels);
  }
  bool append(const double* data, size_t rows) override {
    for (size_t r = 0; r < rows; ++r) {
      const double* row = data + r * (width_ + 1);
      stream_.begin_row(row[0]);
      for (size_t c = 1; c <= width_; ++c) stream_.value(row[c]);
      stream_.end_row();
    }
    return stream_.ok();
  }
  bool flush() override { return stream_.ok(); }
  bool close() override { return stream_.close(); }
  std::string error() const override {
    return stream_.ok() ? "" : "error while writing '" + stream_.path() + "' (disk full?)";
  }

 private:
  CsvStream stream_;
  size_t width_ = 0;
};

}  // namespace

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
