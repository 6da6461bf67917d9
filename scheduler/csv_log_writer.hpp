#pragma once
// A scope log as CSV (README, "Scopes"): header t,<label>,… (each label a csv_cell), one line per row, every
// number in shortest round-trip form (append_number). The one place this text is made: write_csv of an
// in-memory log and the scope writer thread of `blocksim run` both go through it.
//
// Rows are formatted into a fixed buffer that is written out whenever it holds kBuffer bytes or more, so a
// log of any length takes the same memory and formatting a row never allocates. Each write-out ends at the
// end of a row, and a write that fails part-way is cut back to the last complete row (ftruncate), so the file
// holds whole rows only: what a killed run (at a write-out boundary) or a full disk leaves is valid CSV up to
// its last complete row.
#include <cstdio>
#include <string>
#include <vector>

#include "scheduler/log_writer.hpp"

namespace blocksim {

class CsvLogWriter final : public LogWriter {
 public:
  static constexpr size_t kBuffer = size_t{1} << 16;

  CsvLogWriter() = default;
  CsvLogWriter(const CsvLogWriter&) = delete;
  CsvLogWriter& operator=(const CsvLogWriter&) = delete;
  ~CsvLogWriter() override;  // closes, writing out the buffered rows

  // `name` is unused: a CSV file holds one scope. The header is buffered with the first rows, so a file that
  // cannot take it fails at the first write-out like any other write.
  void open(const std::string& path, const std::string& name,
            const std::vector<std::string>& labels) override;
  bool append(const double* data, size_t rows) override;
  bool flush() override;
  bool close() override;
  std::string error() const override { return error_; }

 private:
  bool write_out();
  void failed(const char* what, int err);

  std::FILE* f_ = nullptr;
  std::string path_;
  std::string buf_;           // capacity reserved at open for kBuffer plus one row of the longest numbers
  size_t cols_ = 0;           // t and the values
  long long good_bytes_ = 0;  // bytes in the file, all of them whole lines
  std::string error_;
};

}  // namespace blocksim
