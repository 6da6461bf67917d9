#include "scheduler/h5_growing.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "scheduler/log_options.hpp"

namespace blocksim {

H5GrowingDataset::H5GrowingDataset(hid_t loc, const std::string& name, hsize_t width, int axis, hsize_t chunk,
                                   int compression)
    : width_(width), axis_(axis) {
  const std::string what = "cannot create the dataset '" + name + "'";
  const int rank = width == 0 ? 1 : 2;
  hsize_t dims[2] = {0, 0}, maxdims[2] = {H5S_UNLIMITED, H5S_UNLIMITED}, chunks[2] = {chunk, chunk};
  if (rank == 2) {
    dims[1 - axis] = maxdims[1 - axis] = chunks[1 - axis] = width;
  }
  H5Handle space = h5_checked(H5Screate_simple(rank, dims, maxdims), H5Sclose, what);
  H5Handle dcpl = h5_checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what);
  // every element is written before anyone reads it: no fill value to write first
  if (H5Pset_chunk(dcpl.get(), rank, chunks) < 0 || H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER) < 0)
    throw std::runtime_error(what);
  if (compression > 0 && (H5Pset_shuffle(dcpl.get()) < 0 ||
                          H5Pset_deflate(dcpl.get(), static_cast<unsigned>(compression)) < 0))
    throw std::runtime_error(what + " (deflate)");
  // No chunk cache: the rows come in whole chunks, which HDF5 then writes straight to the file, rather than
  // zeroing a cached chunk, copying the rows into it and writing it when it is evicted.
  H5Handle dapl = h5_checked(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose, what);
  if (H5Pset_chunk_cache(dapl.get(), 0, 0, H5D_CHUNK_CACHE_W0_DEFAULT) < 0) throw std::runtime_error(what);
  set_ = h5_checked(H5Dcreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(),
                               dapl.get()),
                    H5Dclose, what);
}

void H5GrowingDataset::append(const double* data, hsize_t k) {
  if (k == 0) return;
  const int rank = width_ == 0 ? 1 : 2;
  hsize_t size[2] = {n_ + k, width_}, start[2] = {n_, 0}, count[2] = {k, width_};
  if (axis_ == 1) {
    size[0] = width_, size[1] = n_ + k;
    start[0] = 0, start[1] = n_;
    count[0] = width_, count[1] = k;
  }
  const std::string what = "cannot append to an HDF5 dataset";
  if (H5Dset_extent(set_.get(), size) < 0) throw std::runtime_error(what);
  H5Handle file_space = h5_checked(H5Dget_space(set_.get()), H5Sclose, what);
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0)
    throw std::runtime_error(what);
  H5Handle mem_space = h5_checked(H5Screate_simple(rank, count, nullptr), H5Sclose, what);
  if (H5Dwrite(set_.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, data) < 0)
    throw std::runtime_error(what);
  n_ += k;
}

size_t h5_chunk_rows(size_t width) {
  const size_t rows = (size_t{1} << 15) / (width == 0 ? 1 : width);
  return rows < 64 ? 64 : rows;
}

H5RowSink::H5RowSink(H5Handle file, H5GrowingDataset time, H5GrowingDataset values, size_t width, size_t chunk,
                     int axis)
    : file_(std::move(file)),
      time_(std::move(time)),
      values_(std::move(values)),
      width_(width),
      chunk_(chunk),
      axis_(axis),
      t_(chunk),
      v_(chunk * width) {}

void H5RowSink::append(const double* rows, size_t n) {
  const size_t cols = width_ + 1;
  for (size_t r = 0; r < n; ++r) {
    const double* row = rows + r * cols;
    t_[buffered_] = row[0];
    for (size_t c = 0; c < width_; ++c) {
      // axis 0: the chunk is buffered x width row-major; axis 1: width x chunk, its rows the columns
      const size_t at = axis_ == 0 ? buffered_ * width_ + c : c * chunk_ + buffered_;
      v_[at] = row[1 + c];
    }
    if (++buffered_ == chunk_) {
      write_buffer();
      if (H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0) throw std::runtime_error("cannot flush the HDF5 file");
    }
  }
}

void H5RowSink::write_buffer() {
  if (buffered_ == 0) return;
  time_.append(t_.data(), buffered_);
  if (axis_ == 1 && buffered_ < chunk_) {
    // the columns of a partial chunk are `chunk_` apart in the buffer; the dataset wants them contiguous
    for (size_t c = 1; c < width_; ++c)
      for (size_t r = 0; r < buffered_; ++r) v_[c * buffered_ + r] = v_[c * chunk_ + r];
  }
  if (width_ > 0) values_.append(v_.data(), buffered_);
  buffered_ = 0;
}

void H5RowSink::flush() {
  write_buffer();
  if (H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0) throw std::runtime_error("cannot flush the HDF5 file");
}

void H5RowSink::close() {
  write_buffer();
  // Each one is closed whatever the others gave.
  const bool time_closed = time_.close();
  const bool values_closed = values_.close();
  const bool file_closed = file_.reset();
  if (!(time_closed && values_closed && file_closed)) throw std::runtime_error("cannot close the HDF5 file (disk full?)");
}

void H5SinkLogWriter::open(const std::string& path, const std::string& name,
                           const std::vector<std::string>& labels) {
  path_ = path, name_ = name, labels_ = labels;
  make_log_folder(path);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fclose(f) != 0) throw std::runtime_error("cannot write '" + path + "'");
  opened_ = true;
}

template <class F>
bool H5SinkLogWriter::guard(F f) {
  if (!error_.empty() || !opened_) return false;
  try {
    if (!sink_) {
      h5_quiet();  // on the thread that calls HDF5: a thread-safe HDF5 keeps the setting per thread
      // HDF5 creates the file anew rather than truncating open()'s empty one: ext4 takes a file truncated to
      // nothing for one being replaced and, when it is closed, starts writing all of it to the disk, on the
      // thread that closes it (0.2 to 1 ms per file at the end of a run; a new file costs nothing then).
      std::remove(path_.c_str());
      create(path_, name_, labels_);
    }
    f();
  } catch (const std::exception& e) {
    error_ = "error while writing '" + path_ + "': " + e.what();
  }
  return error_.empty();
}

bool H5SinkLogWriter::prepare() {
  return guard([] {});
}

bool H5SinkLogWriter::append(const double* data, size_t rows) {
  return guard([&] { sink_->append(data, rows); });
}

bool H5SinkLogWriter::flush() {
  return guard([&] { sink_->flush(); });
}

bool H5SinkLogWriter::close() {
  if (!opened_) return error_.empty();
  guard([&] { sink_->close(); });
  sink_.reset();
  opened_ = false;
  return error_.empty();
}

}  // namespace blocksim
