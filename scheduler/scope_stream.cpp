#include "scheduler/scope_stream.hpp"

#include <filesystem>
#include <stdexcept>

#include "util/csv_table.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {
constexpr size_t kMaxNumber = 25;  // ",-2.2250738585072014e-308": a comma and the longest shortest form
}  // namespace

CsvStream::~CsvStream() {
  close();
}

void CsvStream::open(const std::string& path, const std::vector<std::string>& labels) {
  close();
  path_ = path;
  rows_ = col_ = 0;
  ok_ = true;
  last_.assign(labels.size(), 0.0);
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write '" + path + "'");
  std::setvbuf(f_, nullptr, _IONBF, 0);  // buf_ is the buffer
  buf_.clear();
  buf_.reserve(kBuffer + (labels.size() + 1) * kMaxNumber + 1);
  buf_ = "t";
  for (const auto& l : labels) buf_.append(",").append(csv_cell(l));
  buf_ += '\n';
  write_out();
}

void CsvStream::begin_row(double t) {
  append_number(buf_, t);
  col_ = 0;
}

void CsvStream::value(double v) {
  buf_ += ',';
  append_number(buf_, v);
  last_[col_++] = v;
}

void CsvStream::end_row() {
  buf_ += '\n';
  ++rows_;
  if (buf_.size() >= kBuffer) write_out();
}

void CsvStream::write_out() {
  if (!buf_.empty() && ok_) ok_ = std::fwrite(buf_.data(), 1, buf_.size(), f_) == buf_.size();
  buf_.clear();  // keeps the capacity
}

bool CsvStream::close() {
  if (!f_) return ok_;
  write_out();
  ok_ = (std::fclose(f_) == 0) && ok_;
  f_ = nullptr;
  return ok_;
}

}  // namespace blocksim
