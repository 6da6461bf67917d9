#pragma once
// Where a piece of user input came from, and the error type every loader throws for bad input.
// The CLI prints it as "FILE:LINE:COL: error: MESSAGE" (plus "note:" lines) and exits with status 2.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace blocksim {

struct SourceLoc {
  std::string file;  // as the user named it (relative paths stay relative)
  int line = 0;      // 1-based; 0 when unknown
  int col = 0;       // 1-based; 0 when unknown
};

class InputError : public std::runtime_error {
 public:
  InputError(SourceLoc loc, std::string message, std::vector<std::string> notes = {})
      : std::runtime_error(message), loc_(std::move(loc)), notes_(std::move(notes)) {}

  const SourceLoc& loc() const { return loc_; }
  const std::vector<std::string>& notes() const { return notes_; }
  void add_note(std::string note) { notes_.push_back(std::move(note)); }

  // "FILE:LINE:COL: error: MESSAGE\nFILE:LINE:COL: note: NOTE" — the contract format.
  std::string formatted() const;

 private:
  SourceLoc loc_;
  std::vector<std::string> notes_;
};

// "file:line:col" (parts that are unknown are left out).
std::string to_string(const SourceLoc& loc);

// Spelling suggestion for "did you mean": the closest candidate within a small edit distance, or "" if none.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace blocksim
