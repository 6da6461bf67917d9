#include "scheduler/mat5_log_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "scheduler/log_options.hpp"
#include "scheduler/mat_log_writer.hpp"
#include "util/utf16.hpp"

namespace blocksim {

namespace {

// MAT-file v5 data types and array classes (MathWorks, "MAT-File Format", tables 1-1 and 1-3)
constexpr uint32_t miINT8 = 1, miUINT16 = 4, miINT32 = 5, miUINT32 = 6, miDOUBLE = 9, miMATRIX = 14,
                   miCOMPRESSED = 15;
constexpr uint32_t mxCELL = 1, mxSTRUCT = 2, mxCHAR = 4, mxDOUBLE = 6;
constexpr uint64_t kFieldName = 32;  // bytes per field name, its terminating zero included

uint64_t pad8(uint64_t n) { return (n + 7) / 8 * 8; }

// The bytes of the file, written straight or through zlib (a miCOMPRESSED element, its size patched at the
// end). Throws std::runtime_error when a write fails.
class Out {
 public:
  explicit Out(std::FILE* f) : f_(f) {}
  ~Out() {
    if (deflating_) deflateEnd(&z_);
  }
  void raw(const void* p, size_t n) {
    if (n > 0 && std::fwrite(p, 1, n, f_) != n) throw std::runtime_error("cannot write the file (disk full?)");
  }
  void bytes(const void* p, size_t n) {
    if (!deflating_) return raw(p, n);
    z_.next_in = static_cast<Bytef*>(const_cast<void*>(p));
    z_.avail_in = static_cast<uInt>(n);
    pump(Z_NO_FLUSH);
  }
  void u32(uint32_t v) { bytes(&v, 4); }
  void tag(uint32_t type, uint64_t size) {
    u32(type);
    u32(static_cast<uint32_t>(size));
  }
  void zeros(size_t n) {
    static const char z[kFieldName] = {};
    bytes(z, n);  // n <= kFieldName
  }
  void padding(uint64_t n) { zeros(static_cast<size_t>(pad8(n) - n)); }

  void begin_compressed(int level) {
    at_ = std::ftell(f_);
    tag(miCOMPRESSED, 0);  // written straight (not deflating yet); its size patched by end_compressed
    std::memset(&z_, 0, sizeof z_);
    if (deflateInit(&z_, level) != Z_OK) throw std::runtime_error("zlib cannot start");
    deflating_ = true;
    compressed_ = 0;
  }
  void end_compressed() {
    z_.avail_in = 0;
    pump(Z_FINISH);
    deflateEnd(&z_);
    deflating_ = false;
    if (compressed_ > std::numeric_limits<uint32_t>::max())
      throw std::runtime_error("the compressed variable is over 4 GiB, more than MAT v5 holds (use 7.3)");
    const uint32_t size = static_cast<uint32_t>(compressed_);
    if (std::fseek(f_, at_ + 4, SEEK_SET) != 0) throw std::runtime_error("cannot write the file");
    raw(&size, 4);
    if (std::fseek(f_, 0, SEEK_END) != 0) throw std::runtime_error("cannot write the file");
  }

 private:
  void pump(int flush) {
    unsigned char buf[1 << 14];
    for (;;) {
      z_.next_out = buf;
      z_.avail_out = sizeof buf;
      const int rc = deflate(&z_, flush);
      if (rc == Z_STREAM_ERROR) throw std::runtime_error("zlib failed");
      const size_t n = sizeof buf - z_.avail_out;
      raw(buf, n);
      compressed_ += n;
      if (flush == Z_FINISH ? rc == Z_STREAM_END : z_.avail_out != 0) return;
    }
  }

  std::FILE* f_;
  z_stream z_{};
  bool deflating_ = false;
  long at_ = 0;
  uint64_t compressed_ = 0;
};

// The sizes of the elements (their contents, tags excluded), so that every tag is written before its contents.
uint64_t header_size(uint64_t name) { return 16 + 16 + 8 + pad8(name); }  // flags, dimensions, name
uint64_t doubles_size(uint64_t n) { return header_size(0) + 8 + n * 8; }
uint64_t char_size(uint64_t units) { return header_size(0) + 8 + pad8(units * 2); }
uint64_t struct_size(uint64_t name, uint64_t fields, uint64_t contents) {
  return header_size(name) + 8 + 8 + fields * kFieldName + contents;
}

// A miMATRIX's tag, array flags, dimensions (rows x cols) and name.
void matrix_header(Out& o, uint64_t size, uint32_t cls, uint64_t rows, uint64_t cols, const std::string& name) {
  if (size > std::numeric_limits<uint32_t>::max())
    throw std::runtime_error("a variable over 4 GiB is more than MAT v5 holds (use mat_version 7.3)");
  o.tag(miMATRIX, size);
  o.tag(miUINT32, 8);
  o.u32(cls);
  o.u32(0);
  o.tag(miINT32, 8);
  o.u32(static_cast<uint32_t>(rows));
  o.u32(static_cast<uint32_t>(cols));
  o.tag(miINT8, name.size());
  o.bytes(name.data(), name.size());
  o.padding(name.size());
}

void struct_header(Out& o, uint64_t contents, const std::string& name, const std::vector<std::string>& fields) {
  matrix_header(o, struct_size(name.size(), fields.size(), contents), mxSTRUCT, 1, 1, name);
  o.u32(miINT32 | (4u << 16));  // the name length as a small data element, as MATLAB (and matio) want it
  o.u32(static_cast<uint32_t>(kFieldName));
  o.tag(miINT8, fields.size() * kFieldName);
  for (const auto& f : fields) {
    o.bytes(f.data(), f.size());
    o.zeros(static_cast<size_t>(kFieldName - f.size()));
  }
}

void char_matrix(Out& o, const std::string& text) {
  const std::u16string units = utf8_to_utf16(text);
  matrix_header(o, char_size(units.size()), mxCHAR, 1, units.size(), "");
  o.tag(miUINT16, units.size() * 2);
  o.bytes(units.data(), units.size() * 2);
  o.padding(units.size() * 2);
}

void double_scalar(Out& o, double v) {
  matrix_header(o, doubles_size(1), mxDOUBLE, 1, 1, "");
  o.tag(miDOUBLE, 8);
  o.bytes(&v, 8);
}

class Mat5Writer final : public LogWriter {
 public:
  explicit Mat5Writer(int compression) : compression_(compression) {}
  ~Mat5Writer() override {
    if (spool_) std::fclose(spool_);
  }

  void open(const std::string& path, const std::string& name, const std::vector<std::string>& labels) override {
    path_ = path, name_ = name, labels_ = labels;
    cols_ = labels.size() + 1;
    make_log_folder(path);
    // An empty file until close: not a MAT-file, so a killed run cannot leave one that looks complete.
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f || std::fclose(f) != 0) throw std::runtime_error("cannot write '" + path + "'");
    const std::string spool = path + ".spool";
    spool_ = std::fopen(spool.c_str(), "w+b");
    if (!spool_) throw std::runtime_error("cannot write '" + spool + "'");
    std::remove(spool.c_str());  // the open stream keeps it: nothing is left behind, whatever happens
    rows_ = 0;
  }
  bool append(const double* data, size_t rows) override {
    if (!error_.empty() || !spool_) return false;
    if (std::fwrite(data, sizeof(double) * cols_, rows, spool_) != rows) {
      error_ = "error while writing '" + path_ + "': cannot spool the rows (disk full?)";
      return false;
    }
    rows_ += rows;
    return true;
  }
  bool flush() override { return error_.empty(); }
  bool close() override {
    if (!spool_) return error_.empty();
    if (error_.empty()) {
      try {
        write();
      } catch (const std::exception& e) {
        error_ = "error while writing '" + path_ + "': " + e.what();
      }
    }
    std::fclose(spool_);
    spool_ = nullptr;
    return error_.empty();
  }
  std::string error() const override { return error_; }

 private:
  // Column c of the spooled rows, in row order, through a buffer of kMat5BufferRows rows.
  void write_column(Out& o, size_t c) {
    if (std::fseek(spool_, 0, SEEK_SET) != 0) throw std::runtime_error("cannot read the spooled rows");
    std::vector<double> rows(kMat5BufferRows * cols_), column(kMat5BufferRows);
    for (uint64_t done = 0; done < rows_;) {
      const size_t n = static_cast<size_t>(std::min<uint64_t>(kMat5BufferRows, rows_ - done));
      if (std::fread(rows.data(), sizeof(double) * cols_, n, spool_) != n)
        throw std::runtime_error("cannot read the spooled rows");
      for (size_t r = 0; r < n; ++r) column[r] = rows[r * cols_ + c];
      o.bytes(column.data(), n * sizeof(double));
      done += n;
    }
  }

  void write() {
    if (std::fflush(spool_) != 0) throw std::runtime_error("cannot spool the rows (disk full?)");
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot open the file");
    try {
      write_to(f);
    } catch (...) {
      std::fclose(f);
      throw;
    }
    if (std::fclose(f) != 0) throw std::runtime_error("cannot close the file (disk full?)");
  }

  void write_to(std::FILE* f) {
    const uint64_t n = rows_, width = labels_.size();
    std::string header = mat_file_header("5.0");
    header.resize(116, ' ');
    header.append(8, '\0');                          // no subsystem data
    header += std::string("\x00\x01", 2) + "IM";  // version 0x0100, written little-endian
    Out o(f);
    o.raw(header.data(), header.size());
    if (compression_ > 0) o.begin_compressed(compression_ > 9 ? 9 : compression_);

    uint64_t cell = header_size(0);
    for (const auto& l : labels_) cell += 8 + char_size(utf8_to_utf16(l).size());
    const uint64_t values = doubles_size(n * width), time = doubles_size(n);
    const uint64_t signals = struct_size(0, 3, (8 + values) + (8 + doubles_size(1)) + (8 + cell));
    const uint64_t block = char_size(utf8_to_utf16(name_).size());
    struct_header(o, (8 + time) + (8 + signals) + (8 + block), mat_variable_name(name_),
                  {"time", "signals", "blockName"});
    matrix_header(o, time, mxDOUBLE, n, 1, "");
    o.tag(miDOUBLE, n * 8);
    write_column(o, 0);
    struct_header(o, (8 + values) + (8 + doubles_size(1)) + (8 + cell), "", {"values", "dimensions", "label"});
    matrix_header(o, values, mxDOUBLE, n, width, "");
    o.tag(miDOUBLE, n * width * 8);
    for (size_t c = 1; c <= width; ++c) write_column(o, c);  // column-major
    double_scalar(o, static_cast<double>(width));
    matrix_header(o, cell, mxCELL, 1, width, "");
    for (const auto& l : labels_) char_matrix(o, l);
    char_matrix(o, name_);
    if (compression_ > 0) o.end_compressed();
  }

  int compression_;
  std::string path_, name_, error_;
  std::vector<std::string> labels_;
  size_t cols_ = 0;
  uint64_t rows_ = 0;
  std::FILE* spool_ = nullptr;
};

}  // namespace

std::unique_ptr<LogWriter> make_mat5_log_writer(int compression) {
  return std::make_unique<Mat5Writer>(compression);
}

}  // namespace blocksim
