// make_log_writer: CSV is csv_log_writer.cpp, MAT and HDF5 are mat_log_writer.cpp and h5_log_writer.cpp.
#include "scheduler/log_writer.hpp"

#include "scheduler/csv_log_writer.hpp"
#include "scheduler/h5_log_writer.hpp"
#include "scheduler/mat_log_writer.hpp"

namespace blocksim {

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
