#include <utility>

#include "logio/log_reader.hpp"
#include "tuning/study/state.hpp"
#include "util/input_error.hpp"

namespace blocksim::tuning {

namespace fs = std::filesystem;

double seconds_since(StudyClock::time_point start) {
  return std::chrono::duration<double>(StudyClock::now() - start).count();
}

const Table& Tables::get(const std::string& path) {
  auto it = cache_.find(path);
  if (it == cache_.end()) it = cache_.emplace(path, read_log_table(path)).first;
  return it->second;
}

std::size_t column_of(const Table& t, const std::string& name, const SourceLoc& where) {
  if (const auto c = t.find(name)) return *c;
  InputError err(where, "'" + t.file + "' has no column '" + name + "'");
  const std::string guess = closest_match(name, t.names);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  throw err;
}

StudyState::StudyState(StudyArgs a, StudySpec sp, std::ostream& e, StudyClock::time_point t0)
    : args(std::move(a)), spec(std::move(sp)), err(e), start(t0) {}

std::string StudyState::run_file(const StudyEntry& e, const std::string& file) const {
  return (dir / "runs" / e.id / file).string();
}

std::string StudyState::best_file(const StudyEntry& e) const {
  return (dir / "tune" / e.id / "best.yaml").string();
}

}  // namespace blocksim::tuning
