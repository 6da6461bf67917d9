#include "inspect/discover.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "logio/log_reader.hpp"
#include "util/column_name.hpp"
#include "util/csv_table.hpp"
#include "util/input_error.hpp"

namespace blocksim::inspect {

namespace fs = std::filesystem;

namespace {

std::string without_partial(const std::string& name) {
  constexpr std::string_view partial = ".partial";
  if (name.size() > partial.size() && name.ends_with(partial)) return name.substr(0, name.size() - partial.size());
  return name;
}

std::string scope_name(const fs::path& file) { return fs::path(without_partial(file.filename().string())).stem().string(); }

bool is_csv_name(const fs::path& file) { return fs::path(without_partial(file.filename().string())).extension() == ".csv"; }

std::string label_of(const fs::path& root) {
  const fs::path abs = fs::weakly_canonical(fs::absolute(root));
  const std::string name = abs.filename().string();
  return name.empty() ? abs.string() : name;
}

std::string join_run(const std::string& prefix, const std::string& rel) {
  if (rel.empty() || rel == ".") return prefix.empty() ? "." : prefix;
  return prefix.empty() ? rel : prefix + "/" + rel;
}

}  // namespace

bool is_scope_log(const std::string& path) {
  const fs::path p(path);
  if (!is_csv_name(p)) return log_format_of(path) != LogFormat::Csv;
  const auto header = read_csv_header(path);
  return !header.empty() && split_unit(header.front()).name == "t";
}

Sources discover(const std::vector<std::string>& paths) {
  Sources out;
  const bool several = paths.size() > 1;
  for (const std::string& path : paths) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) throw InputError({path, 0, 0}, "no such file or folder");
    if (fs::is_regular_file(st)) {
      if (!is_scope_log(path))
        throw InputError({path, 1, 1}, "not a scope log: a scope's CSV file starts with the time column t "
                                       "(or give an .h5 or .mat log, or a folder)");
      const std::string parent = label_of(fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path());
      out.scopes.push_back({parent, scope_name(path), path});
      continue;
    }
    if (!fs::is_directory(st)) throw InputError({path, 0, 0}, "neither a file nor a folder");
    const std::string prefix = several ? label_of(path) : "";
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(path, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_regular_file()) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    std::map<std::string, TuningSource> tunings;
    const std::size_t before = out.scopes.size();
    for (const fs::path& f : files) {
      const std::string rel_dir = fs::relative(f.parent_path(), path).generic_string();
      const std::string name = f.filename().string();
      if (name == "metrics.csv" && (rel_dir.empty() || rel_dir == ".")) {
        out.metrics.push_back(f.string());
        continue;
      }
      if (name == "best.yaml" || name == "convergence.csv") {
        TuningSource& t = tunings[rel_dir];
        t.name = join_run(prefix, rel_dir);
        (name == "best.yaml" ? t.best_yaml : t.convergence_csv) = f.string();
        continue;
      }
      if (!is_csv_name(f) && log_format_of(f.string()) == LogFormat::Csv) continue;  // figures, reports
      if (!is_scope_log(f.string())) continue;  // metrics and sweep tables
      out.scopes.push_back({join_run(prefix, rel_dir), scope_name(f), f.string()});
    }
    if (out.scopes.size() == before)
      throw InputError({path, 0, 0}, "no scope logs in this folder (CSV files whose first column is t, .h5 or "
                                     ".mat logs), at any depth");
    for (auto& [dir, t] : tunings) out.tunings.push_back(std::move(t));
  }
  // two PATHs that name the same run (two files of one folder are fine; one scope twice is not)
  std::set<std::pair<std::string, std::string>> seen;
  for (auto& s : out.scopes) {
    const std::string base = s.scope;
    for (int k = 2; !seen.insert({s.run, s.scope}).second; ++k) s.scope = base + " (" + std::to_string(k) + ")";
  }
  return out;
}

}  // namespace blocksim::inspect
