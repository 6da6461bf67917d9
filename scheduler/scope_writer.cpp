#include "scheduler/scope_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "scheduler/csv_log_writer.hpp"
#include "scheduler/log_options.hpp"

namespace blocksim {

namespace fs = std::filesystem;

void write_csv(const ScopeLog& log, const std::string& path) {
  CsvLogWriter w;
  w.open(path, "", log.labels);
  const bool ok = w.append(log.data.data(), log.rows()) && w.close();
  if (!ok) throw std::runtime_error(w.error());
}

namespace {
// Complete rows in a scope's CSV file left by a writer that failed (its header is not a row).
size_t rows_in_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return 0;  // /dev/full and the like
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return 0;
  size_t lines = 0;
  char buf[1 << 16];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;)
    lines += static_cast<size_t>(std::count(buf, buf + n, '\n'));
  std::fclose(f);
  return lines > 0 ? lines - 1 : 0;
}
}  // namespace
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
  const bool appended = writer->append(log.data.data(), log.rows());
  const bool closed = writer->close();  // whether or not the rows went in
  if (!(appended && closed)) throw std::runtime_error(writer->error());
}

std::vector<WrittenScope> write_scopes(const Context& ctx, const std::string& out_dir, bool run_ok) {
  std::vector<WrittenScope> out;
  for (const auto& log : ctx.logs()) {
    const fs::path final_path = fs::path(out_dir) / log.file;
    const std::string partial = final_path.string() + ".partial";
    WrittenScope w;
    w.labels = log.labels;
    if (log.stream >= 0) {  // streamed during the run: the file is there already
      const ScopeLogThread& t = *ctx.log_thread();
      const size_t k = static_cast<size_t>(log.stream);
      if (t.scope(k).path != partial)
        throw std::logic_error("scope file '" + t.scope(k).path + "' was streamed elsewhere than '" +
                               partial + "'");
      if (const std::string why = t.error(k); !why.empty()) {
        // simulate() failed the run with this error; the file keeps the rows its writer wrote.
        if (run_ok) throw std::runtime_error(why);
        // (A binary file's rows are not counted: its reader may not open a file cut short.)
        w.rows = log.format == LogFormat::Csv ? rows_in_file(partial) : 0;
      } else {
        w.rows = t.rows(k);
        if (w.rows > 0) w.last.assign(t.last_row(k) + 1, t.last_row(k) + 1 + log.width);
      }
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
