#pragma once
// One scope log's file in one format (README, "Scopes"): CSV, MAT or HDF5. A writer receives whole rows (t and
// the logged values) in blocks and turns them into bytes; whoever calls it (the scope's writer thread) decides
// when. Each format documents what a run that is killed between flushes leaves behind.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "logio/log_format.hpp"

namespace blocksim {

class LogWriter {
 public:
  virtual ~LogWriter() = default;

  // Creates the file (and its folder) for rows of t followed by labels.size() values, with whatever header the
  // format has. `name` is the scope's name (the variable or group the formats with several use). Throws
  // std::runtime_error naming the path when the file cannot be created.
  virtual void open(const std::string& path, const std::string& name, const std::vector<std::string>& labels) = 0;
  // The part of opening that may take time (HDF5 lays out its file), done by the scope writer thread before
  // it writes the first rows, so that the simulation thread does not wait for it. append, flush and close do
  // it themselves when nobody has. False when it fails (error() says why).
  virtual bool prepare() { return true; }
  // Appends `rows` rows, row-major: t then the values of each. False once any write has failed.
  virtual bool append(const double* data, size_t rows) = 0;
  // Makes every row appended so far readable in the file, as the format allows. False if a write failed.
  virtual bool flush() = 0;
  // Finishes and closes the file. False if any write failed; error() then says why.
  virtual bool close() = 0;
  virtual std::string error() const = 0;  // "" while every write succeeded
};

// Throws std::runtime_error naming the Debian package when this build lacks the format's library.
std::unique_ptr<LogWriter> make_log_writer(LogFormat format);

}  // namespace blocksim
