#pragma once
// A scope's CSV written while the run goes (`blocksim run`): rows are formatted into a fixed buffer that is
// written out whenever it holds more than kBuffer bytes, so a run of any length takes the same memory and
// recording a row never allocates. The file holds whole rows only after each write-out, and close() writes
// the rest, so a failed run leaves valid CSV up to its last complete row. The bytes are those write_csv
// writes for the same rows.
#include <cstdio>
#include <string>
#include <vector>

namespace blocksim {

class CsvStream {
 public:
  static constexpr size_t kBuffer = size_t{1} << 16;

  CsvStream() = default;
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;
  ~CsvStream();  // closes, writing out the buffered rows

  // Creates the file (and its folder) and writes the header t,<label>,…; each row has labels.size() values
  // after t. Throws std::runtime_error when the file cannot be created.
  void open(const std::string& path, const std::vector<std::string>& labels);

  void begin_row(double t);
  void value(double v);  // labels.size() of them per row
  void end_row();

  // Writes out the buffer and closes the file. False if any write failed (disk full?).
  bool close();

  const std::string& path() const { return path_; }
  size_t rows() const { return rows_; }
  const std::vector<double>& last() const { return last_; }  // the values of the last row, after t
  bool ok() const { return ok_; }

 private:
  void write_out();

  std::FILE* f_ = nullptr;
  std::string path_;
  std::string buf_;  // capacity reserved at open for kBuffer plus one row of the longest numbers
  std::vector<double> last_;
  size_t col_ = 0, rows_ = 0;
  bool ok_ = true;
};

}  // namespace blocksim
