#include "scheduler/scope_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "util/csv_table.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace fs = std::filesystem;

void write_csv(const ScopeLog& log, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  std::string line = "t";
  for (const auto& l : log.labels) line.append(",").append(csv_cell(l));
  line += '\n';
  const size_t cols = static_cast<size_t>(log.width) + 1;
  bool ok = std::fwrite(line.data(), 1, line.size(), f) == line.size();
  for (size_t r = 0; ok && r < log.rows(); ++r) {
    line.clear();
    for (size_t c = 0; c < cols; ++c) {
      if (c) line += ',';
      append_number(line, log.data[r * cols + c]);
    }
    line += '\n';
    ok = std::fwrite(line.data(), 1, line.size(), f) == line.size();
  }
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) throw std::runtime_error("error while writing '" + path + "' (disk full?)");
}

std::vector<WrittenScope> write_scopes(const Context& ctx, const std::string& out_dir, bool run_ok) {
  std::vector<WrittenScope> out;
  for (const auto& log : ctx.logs()) {
    const fs::path final_path = fs::path(out_dir) / log.file;
    const std::string partial = final_path.string() + ".partial";
    WrittenScope w;
    w.labels = log.labels;
    if (const CsvStream* s = log.stream.get()) {  // streamed during the run: the file is there already
      if (s->path() != partial)
        throw std::logic_error("scope file '" + s->path() + "' was streamed elsewhere than '" + partial +
                               "'");
      if (!s->ok()) throw std::runtime_error("error while writing '" + partial + "' (disk full?)");
      w.rows = s->rows();
      if (w.rows > 0) w.last = s->last();
    } else {
      fs::create_directories(final_path.parent_path());
      write_csv(log, partial);
      w.rows = log.rows();
      if (w.rows > 0) {
        for (int c = 1; c <= log.width; ++c) w.last.push_back(log.at(w.rows - 1, c));
      }
    }
    if (run_ok) {
      fs::rename(partial, final_path);  // atomic on one file system: readers see old or new, never half
      w.path = final_path.string();
    } else {
      w.path = partial;
    }
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace blocksim
