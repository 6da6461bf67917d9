#pragma once
// Progress of a long tuning or sweep on stderr: on a terminal one redrawn line (bar, best so far, ETA); in a
// log file or pipe a plain line every `every` steps and at the last, so logs stay readable.
#include <cstddef>
#include <iosfwd>
#include <string>

namespace blocksim::tuning {

class Progress {
 public:
  // `total` steps (iterations or runs); `first` are already done, in `first_seconds` (a resumed run).
  Progress(std::ostream& out, bool terminal, std::string what, std::size_t total, std::size_t first = 0,
           double first_seconds = 0, std::size_t every = 10);
  // After step `done` (1-based); `seconds` since the start of the whole job (including before a resume).
  void update(std::size_t done, double best, std::size_t failures, double seconds);
  // A line of its own (a note), without breaking the redrawn bar.
  void note(const std::string& text);
  // Ends the redrawn line (terminal mode).
  void finish();

  // "3.2 s", "4 min 05 s", "1 h 02 min".
  static std::string duration(double seconds);

 private:
  std::ostream& out_;
  bool terminal_;
  std::string what_;
  std::size_t total_, first_, every_;
  double first_seconds_;
  bool drawn_ = false;
};

}  // namespace blocksim::tuning
