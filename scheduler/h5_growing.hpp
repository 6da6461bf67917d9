#pragma once
// The part the h5 and MAT v7.3 logs share: HDF5 datasets of doubles that grow as rows come, chunked (rows are
// only ever appended, so a chunk is written once, whole), optionally deflated.
#include <hdf5.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "logio/h5_attributes.hpp"
#include "logio/h5_handle.hpp"
#include "scheduler/log_writer.hpp"

namespace blocksim {

class H5GrowingDataset {
 public:
  // A dataset of `width` doubles per record, growing along `axis`: 0 gives records as rows (N x width, h5's
  // layout; width 0: a 1-D dataset of N), 1 as columns (width x N: how MAT v7.3 stores MATLAB's N x width, its
  // dimensions reversed). `chunk` records per chunk; `compression` 1..9 deflates (with shuffle), 0 does not.
  H5GrowingDataset(hid_t loc, const std::string& name, hsize_t width, int axis, hsize_t chunk, int compression);

  // Appends k records laid out as the dataset is (axis 0: k x width, axis 1: width x k, row-major). Throws
  // std::runtime_error when HDF5 fails.
  void append(const double* data, hsize_t k);
  hid_t id() const { return set_.get(); }
  hsize_t records() const { return n_; }
  bool close() { return set_.reset(); }

 private:
  H5Handle set_;
  hsize_t width_ = 0, n_ = 0;
  int axis_ = 0;
};

}  // namespace blocksim

namespace blocksim {

// Rows (t, then `width` values) buffered into whole chunks and appended to a time dataset and a values
// dataset of one HDF5 file, which is flushed (H5Fflush) after each chunk: a run killed between two chunks
// leaves a file that HDF5 reads as it was at the last flush. `axis` as H5GrowingDataset's.
class H5RowSink {
 public:
  H5RowSink(H5Handle file, H5GrowingDataset time, H5GrowingDataset values, size_t width, size_t chunk, int axis);
  // Throw std::runtime_error when HDF5 fails.
  void append(const double* rows, size_t n);
  void flush();  // writes the buffered rows (a partial chunk) and flushes the file
  hid_t file() const { return file_.get(); }
  // Writes what is buffered, closes the datasets and the file; throws when any of it fails.
  void close();

 private:
  void write_buffer();

  H5Handle file_;
  H5GrowingDataset time_, values_;
  size_t width_, chunk_;
  int axis_;
  std::vector<double> t_, v_;  // the rows of the chunk being filled, laid out as the datasets are
  size_t buffered_ = 0;
};

// Records per chunk for rows of `width` values: about 256 KiB of values per chunk, at least 64 rows.
size_t h5_chunk_rows(size_t width);

// A LogWriter over an H5RowSink (the h5 and the MAT v7.3 logs). open() is quick, on the caller's thread: it
// makes the folder and an empty file at the path (so an unwritable path fails there), which no reader takes
// for a log. The HDF5 file itself is laid out by the format's create(), in prepare(), which the scope writer
// thread calls before the first rows: HDF5's start-up (the library, its metadata cache) stays off the
// simulation thread. The rows, the flushes, the closing and the first error, kept with the path, are here.
class H5SinkLogWriter : public LogWriter {
 public:
  void open(const std::string& path, const std::string& name, const std::vector<std::string>& labels) final;
  bool prepare() override;
  bool append(const double* data, size_t rows) override;
  bool flush() override;
  bool close() override;
  std::string error() const override { return error_; }

 protected:
  explicit H5SinkLogWriter(int compression) : compression_(compression) {}
  // Creates the HDF5 file at `path` (replacing the empty one) in the format's layout and calls start(); throws
  // std::runtime_error when HDF5 fails.
  virtual void create(const std::string& path, const std::string& name, const std::vector<std::string>& labels) = 0;
  // The sink from H5RowSink's arguments, flushed at once: the empty log is readable from the start.
  template <class... Args>
  void start(Args&&... args) {
    sink_.emplace(std::forward<Args>(args)...);
    sink_->flush();
  }

  int compression_;

 private:
  template <class F>
  bool guard(F f);

  std::string path_, name_;  // set by open()
  std::vector<std::string> labels_;
  bool opened_ = false;  // open() succeeded and close() has not run
  std::string error_;
  std::optional<H5RowSink> sink_;
};

}  // namespace blocksim
