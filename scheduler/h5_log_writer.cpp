#include "scheduler/h5_log_writer.hpp"

#include <optional>
#include <stdexcept>

#include "scheduler/h5_growing.hpp"

namespace blocksim {

namespace {

class H5LogWriter final : public H5SinkLogWriter {
 public:
  explicit H5LogWriter(int compression) : H5SinkLogWriter(compression) {}

  void create(const std::string& path, const std::string& name, const std::vector<std::string>& labels) override {
    const std::string what = "HDF5 cannot create the file";
    H5Handle file = h5_checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, what);
    // a scope inside a subsystem (plant/scope) is a group inside a group
    H5Handle lcpl = h5_checked(H5Pcreate(H5P_LINK_CREATE), H5Pclose, what);
    H5Pset_create_intermediate_group(lcpl.get(), 1);
    H5Handle group =
        h5_checked(H5Gcreate2(file.get(), name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose, what);
    const size_t width = labels.size(), chunk = h5_chunk_rows(width);
    H5GrowingDataset t(group.get(), "t", 0, 0, chunk, compression_);
    H5GrowingDataset values(group.get(), "values", width, 0, chunk, compression_);
    h5_strings_attribute(values.id(), "labels", labels);
    start(std::move(file), std::move(t), std::move(values), width, chunk, 0);
  }
};

}  // namespace

std::unique_ptr<LogWriter> make_h5_log_writer(int compression) {
  return std::make_unique<H5LogWriter>(compression);
}

}  // namespace blocksim
