#include "scheduler/csv_log_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "util/csv_table.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {
constexpr size_t kMaxNumber = 25;  // ",-2.2250738585072014e-308": a comma and the longest shortest form
}  // namespace

CsvLogWriter::~CsvLogWriter() {
  close();
}

void CsvLogWriter::open(const std::string& path, const std::string& /*name*/,
                        const std::vector<std::string>& labels) {
  close();
  path_ = path;
  error_.clear();
  good_bytes_ = 0;
  cols_ = labels.size() + 1;
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  std::setvbuf(f_, nullptr, _IONBF, 0);  // buf_ is the buffer
  buf_.clear();
  buf_.reserve(kBuffer + cols_ * kMaxNumber + 1);
  buf_ = "t";
  for (const auto& l : labels) buf_.append(",").append(csv_cell(l));
  buf_ += '\n';
}

bool CsvLogWriter::append(const double* data, size_t rows) {
  if (!f_ || !error_.empty()) return false;
  for (size_t r = 0; r < rows; ++r, data += cols_) {
    append_number(buf_, data[0]);
    for (size_t c = 1; c < cols_; ++c) {
      buf_ += ',';
      append_number(buf_, data[c]);
    }
    buf_ += '\n';
    if (buf_.size() >= kBuffer && !write_out()) return false;
  }
  return true;
}

bool CsvLogWriter::write_out() {
  if (buf_.empty() || !error_.empty()) return error_.empty();
  errno = 0;
  const size_t wrote = std::fwrite(buf_.data(), 1, buf_.size(), f_);
  if (wrote == buf_.size()) {
    good_bytes_ += static_cast<long long>(wrote);
  } else {
    failed("cannot write", errno);
    // Part of a line may have gone out: cut the file back to its last whole line (a device such as /dev/full
    // cannot be truncated, and took nothing).
    // Its result changes nothing: the error is already set.
    if (wrote > 0) {
      [[maybe_unused]] const int cut = ::ftruncate(::fileno(f_), static_cast<off_t>(good_bytes_));
    }
  }
  buf_.clear();  // keeps the capacity
  return error_.empty();
}

bool CsvLogWriter::flush() {
  if (!f_) return error_.empty();
  return write_out();  // the FILE is unbuffered: written out is in the file
}

bool CsvLogWriter::close() {
  if (!f_) return error_.empty();
  write_out();
  errno = 0;
  if (std::fclose(f_) != 0 && error_.empty()) failed("cannot close", errno);
  f_ = nullptr;
  return error_.empty();
}

void CsvLogWriter::failed(const char* what, int err) {
  error_ = std::string(what) + " '" + path_ +
           "': " + (err != 0 ? std::strerror(err) : "write failed (disk full?)");
}

}  // namespace blocksim
