#include "util/input_error.hpp"

#include <algorithm>
#include <cctype>

namespace blocksim {

std::string to_string(const SourceLoc& loc) {
  // append() rather than operator+: GCC 12 gives a false -Wrestrict warning on the latter.
  std::string s = loc.file.empty() ? std::string("<input>") : loc.file;
  if (loc.line > 0) {
    s.append(":").append(std::to_string(loc.line));
    if (loc.col > 0) s.append(":").append(std::to_string(loc.col));
  }
  return s;
}

std::string InputError::formatted() const {
  const std::string where = to_string(loc_);
  std::string out = where;
  out.append(": error: ").append(what());
  for (const auto& note : notes_) out.append("\n").append(where).append(": note: ").append(note);
  return out;
}

namespace {
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  // Distances ignore case (`$Kp` finds `$kp`), and among equally close candidates the one that also matches
  // in case wins (`$ke` finds `$ke` before `$Ke`).
  const auto lower = [](std::string s) {
    for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return s;
  };
  const std::string folded = lower(word);
  std::string best;
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1, best_exact = 0;
  for (const auto& c : candidates) {
    const size_t d = edit_distance(folded, lower(c));
    if (d > best_d) continue;
    const size_t exact = edit_distance(word, c);
    if (d < best_d || (d == best_d && !best.empty() && exact < best_exact))
      best_d = d, best_exact = exact, best = c;
  }
  return best;
}

}  // namespace blocksim
