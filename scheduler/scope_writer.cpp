#include "scheduler/scope_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "scheduler/log_options.hpp"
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

void use_log_format(Context& ctx, LogFormat format) {
  for (auto& log : ctx.logs()) {
    if (log.format_given) continue;
    log.format = format;
    if (format != LogFormat::Csv) log.file = log_file_name(log.file, format);
  }
}

void write_log(const ScopeLog& log, const std::string& name, const std::string& path) {
  if (log.format == LogFormat::Csv) return write_csv(log, path);
  const auto writer = make_log_writer(log.format, log.options);
  writer->open(path, name, log.labels);
  const bool ok = writer->append(log.data.data(), log.rows()) & writer->close();
  if (!ok) throw std::runtime_error(writer->error());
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
      make_log_folder(partial);
      write_log(log, ctx.diagram().block(log.block).name, partial);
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
