#include "bench/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>

#include "util/input_error.hpp"
#include "util/yaml_util.hpp"

namespace blocksim::bench {

double best_of(std::vector<double> values, Best best) {
  std::sort(values.begin(), values.end());
  switch (best) {
    case Best::Min:
      return values.front();
    case Best::Max:
      return values.back();
    case Best::Median:
      break;
  }
  return values[(values.size() - 1) / 2];
}

namespace {

namespace fs = std::filesystem;

// One figure of the outputs: `key` of every repetition of `benchmark` in `file` (a Google Benchmark JSON
// file), or of every row of `file` (a text table: FILE.txt) whose columns have the values of `where`, reduced
// by `best`.
struct Measure {
  std::string file;                                        // relative to the outputs' folder
  std::string benchmark;                                   // the entry's "name"
  std::vector<std::pair<std::string, std::string>> where;  // column, value
  std::string key;  // cpu_time, rtf, items_per_second, a counter; a text table's column
  Best best = Best::Min;
};

bool is_text_table(const std::string& file) {
  return file.ends_with(".txt");
}

struct Target {
  bool on_ratio = false;  // the ratio value / baseline, else the value
  std::string op;         // <=, >=, <, >
  double limit = 0;
  std::string text;  // as written
};

struct Figure {
  std::string name;
  std::optional<Measure> value, baseline;
  std::vector<Target> targets;
  std::string note;
  int digits = 0;
};

struct Section {
  std::string name, title, value_heading, baseline_heading;
  std::vector<Figure> figures;
};

Best parse_best(const YAML::Node& node, const std::string& file) {
  const std::string s = yaml_string(node, file, "best");
  if (s == "min") return Best::Min;
  if (s == "max") return Best::Max;
  if (s == "median") return Best::Median;
  throw InputError(loc_of(node, file), "best must be min, max or median, got '" + s + "'");
}

// Section defaults, then the figure's own fields: a benchmark name alone, or a map of some of file,
// benchmark, key, best.
Measure parse_measure(const YAML::Node& node, const std::string& file, Measure m) {
  if (node.IsScalar()) {
    m.benchmark = yaml_string(node, file, "a benchmark name");
  } else {
    check_keys(node, file, {"file", "benchmark", "where", "key", "best"}, "a measure");
    if (node["file"]) m.file = yaml_string(node["file"], file, "file");
    if (node["benchmark"]) m.benchmark = yaml_string(node["benchmark"], file, "benchmark");
    if (const YAML::Node w = node["where"]) {
      require_map(w, file, "where");
      for (const auto& kv : w) m.where.emplace_back(kv.first.Scalar(), yaml_string(kv.second, file, "where"));
    }
    if (node["key"]) m.key = yaml_string(node["key"], file, "key");
    if (node["best"]) m.best = parse_best(node["best"], file);
  }
  if (m.file.empty() || m.key.empty() || (is_text_table(m.file) ? m.where.empty() : m.benchmark.empty())) {
    throw InputError(loc_of(node, file),
                     "a measure needs a file, a key and a benchmark name (a .txt table: a 'where'), "
                     "here or in the section's defaults");
  }
  return m;
}

// "[ratio] OP NUMBER", OP one of <=, >=, <, >.
Target parse_target(const YAML::Node& node, const std::string& file) {
  Target t;
  t.text = yaml_string(node, file, "target");
  std::istringstream in(t.text);
  std::string word;
  in >> word;
  if (word == "ratio") {
    t.on_ratio = true;
    in >> word;
  }
  t.op = word;
  std::string number;
  in >> number;
  std::string rest;
  in >> rest;
  char* end = nullptr;
  t.limit = std::strtod(number.c_str(), &end);
  const bool ok_op = t.op == "<=" || t.op == ">=" || t.op == "<" || t.op == ">";
  if (!ok_op || number.empty() || *end != '\0' || !rest.empty()) {
    throw InputError(loc_of(node, file),
                     "a target is '[ratio] OP NUMBER' with OP <=, >=, < or >, got '" + t.text + "'");
  }
  return t;
}

std::vector<Section> parse_targets(const std::string& file) {
  const YAML::Node root = load_yaml_file(file, "a targets file");
  require_map(root, file, "the targets file");
  check_keys(root, file, {"sections"}, "the targets file");
  const YAML::Node sections = root["sections"];
  if (!sections || !sections.IsSequence()) {
    throw InputError(loc_of(sections ? sections : root, file), "the targets file needs a list 'sections'");
  }
  std::vector<Section> out;
  for (const auto& sn : sections) {
    require_map(sn, file, "a section");
    check_keys(sn, file, {"name", "title", "value", "baseline", "defaults", "digits", "figures"},
               "a section");
    Section s;
    s.name = yaml_string(sn["name"], file, "name");
    s.title = sn["title"] ? yaml_string(sn["title"], file, "title") : s.name;
    s.value_heading = sn["value"] ? yaml_string(sn["value"], file, "value") : "value";
    if (sn["baseline"]) s.baseline_heading = yaml_string(sn["baseline"], file, "baseline");
    Measure defaults;
    if (const YAML::Node d = sn["defaults"]) {
      require_map(d, file, "defaults");
      check_keys(d, file, {"file", "key", "best"}, "defaults");
      if (d["file"]) defaults.file = yaml_string(d["file"], file, "file");
      if (d["key"]) defaults.key = yaml_string(d["key"], file, "key");
      if (d["best"]) defaults.best = parse_best(d["best"], file);
    }
    const int digits = sn["digits"] ? static_cast<int>(yaml_whole(sn["digits"], file, "digits", 0, 9)) : 2;
    const YAML::Node figures = sn["figures"];
    if (!figures || !figures.IsSequence()) {
      throw InputError(loc_of(figures ? figures : sn, file), "a section needs a list 'figures'");
    }
    for (const auto& fn : figures) {
      require_map(fn, file, "a figure");
      check_keys(fn, file, {"figure", "value", "baseline", "target", "note", "digits"}, "a figure");
      Figure f;
      f.name = yaml_string(fn["figure"], file, "figure");
      if (!fn["value"]) throw InputError(loc_of(fn, file), "figure '" + f.name + "' has no value");
      f.value = parse_measure(fn["value"], file, defaults);
      if (fn["baseline"]) {
        if (s.baseline_heading.empty()) {
          throw InputError(loc_of(fn["baseline"], file),
                           "a baseline in a section without a 'baseline' heading");
        }
        f.baseline = parse_measure(fn["baseline"], file, defaults);
      }
      if (const YAML::Node t = fn["target"]) {
        if (t.IsSequence()) {
          for (const auto& one : t) f.targets.push_back(parse_target(one, file));
        } else {
          f.targets.push_back(parse_target(t, file));
        }
      }
      for (const auto& t : f.targets) {
        if (t.on_ratio && !f.baseline) {
          throw InputError(loc_of(fn["target"], file), "a ratio target for a figure without a baseline");
        }
      }
      if (fn["note"]) f.note = yaml_string(fn["note"], file, "note");
      f.digits = fn["digits"] ? static_cast<int>(yaml_whole(fn["digits"], file, "digits", 0, 9)) : digits;
      s.figures.push_back(std::move(f));
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The benchmark outputs, each read once: a file that does not exist or is empty is absent (its rows are "not
// run"); any other must be a Google Benchmark JSON object with a list "benchmarks" of maps with a "name".
class Outputs {
 public:
  explicit Outputs(std::string dir) : dir_(std::move(dir)) {}

  std::optional<double> get(const Measure& m) {
    if (is_text_table(m.file)) return get_from_table(m);
    const YAML::Node* list = load(m.file);
    if (list == nullptr) return std::nullopt;
    const std::string path = path_of(m.file);
    std::vector<double> values;
    for (const auto& entry : *list) {
      if (entry["name"].Scalar() != m.benchmark) continue;
      // With --benchmark_repetitions Google Benchmark adds the mean, median, stddev and cv of the
      // repetitions as entries of their own (named NAME_mean, ..., run_type "aggregate"): only the
      // repetitions themselves count.
      if (const YAML::Node rt = entry["run_type"]; rt && rt.IsScalar() && rt.Scalar() == "aggregate")
        continue;
      const YAML::Node v = entry[m.key];
      if (!v) continue;
      values.push_back(yaml_number(v, path, "'" + m.key + "' of benchmark '" + m.benchmark + "'"));
    }
    if (values.empty()) return std::nullopt;
    return best_of(std::move(values), m.best);
  }

 private:
  // A table as the stiff comparisons' tools print it (bench/cvode_plain.cpp, bench/scipy_stiff.py): a header
  // line of column names, then rows of cells separated by blanks. Lenient, as those are printed tables: a
  // row without the key's column or with no number there ("-": not measured) is left out.
  struct TextTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
  };

  std::optional<double> get_from_table(const Measure& m) {
    const TextTable* t = load_table(m.file);
    if (t == nullptr) return std::nullopt;
    auto column = [&](const std::string& name) -> std::optional<std::size_t> {
      const auto it = std::find(t->header.begin(), t->header.end(), name);
      if (it == t->header.end()) return std::nullopt;
      return static_cast<std::size_t>(it - t->header.begin());
    };
    const std::optional<std::size_t> key = column(m.key);
    if (!key) return std::nullopt;
    std::vector<std::pair<std::size_t, std::string>> where;
    for (const auto& [name, value] : m.where) {
      const std::optional<std::size_t> c = column(name);
      if (!c) return std::nullopt;
      where.emplace_back(*c, value);
    }
    std::vector<double> values;
    for (const auto& row : t->rows) {
      const bool match = std::all_of(where.begin(), where.end(), [&](const auto& w) {
        return w.first < row.size() && row[w.first] == w.second;
      });
      if (!match || *key >= row.size()) continue;
      char* end = nullptr;
      const double v = std::strtod(row[*key].c_str(), &end);
      if (end != row[*key].c_str() && *end == '\0' && std::isfinite(v)) values.push_back(v);
    }
    if (values.empty()) return std::nullopt;
    return best_of(std::move(values), m.best);
  }

  const TextTable* load_table(const std::string& file) {
    auto it = tables_.find(file);
    if (it == tables_.end()) {
      std::optional<TextTable> table;
      if (std::ifstream in(path_of(file)); in) {
        table.emplace();
        for (std::string line; std::getline(in, line);) {
          std::istringstream cells(line);
          std::vector<std::string> row;
          for (std::string c; cells >> c;) row.push_back(c);
          if (row.empty()) continue;
          if (table->header.empty()) {
            table->header = std::move(row);
          } else {
            table->rows.push_back(std::move(row));
          }
        }
      }
      it = tables_.emplace(file, std::move(table)).first;
    }
    return it->second ? &*it->second : nullptr;
  }

  std::string path_of(const std::string& file) const { return (fs::path(dir_) / file).string(); }

  const YAML::Node* load(const std::string& file) {
    auto it = files_.find(file);
    if (it == files_.end()) {
      const std::string path = path_of(file);
      std::optional<YAML::Node> list;
      std::error_code ec;
      // An empty file is a program that ran no benchmark (Google Benchmark leaves its --benchmark_out empty
      // when --benchmark_filter matches none): "not run" as well.
      if (fs::exists(path, ec) && fs::file_size(path, ec) > 0) {
        const YAML::Node root = load_yaml_file(path, "a benchmark output");
        const YAML::Node b = root.IsMap() ? root["benchmarks"] : YAML::Node();
        if (!b || !b.IsSequence()) {
          throw InputError(loc_of(root, path), "not a Google Benchmark JSON file: no list \"benchmarks\"");
        }
        for (const auto& entry : b) {
          if (!entry.IsMap() || !entry["name"] || !entry["name"].IsScalar()) {
            throw InputError(loc_of(entry, path), "a benchmark entry must be an object with a \"name\"");
          }
        }
        list = b;
      }
      it = files_.emplace(file, std::move(list)).first;
    }
    return it->second ? &*it->second : nullptr;
  }

  std::string dir_;
  std::map<std::string, std::optional<YAML::Node>> files_;
  std::map<std::string, std::optional<TextTable>> tables_;
};

constexpr const char* kNotRun = "not run";

// A figure with `digits` decimals, or "not run".
std::string cell(const std::optional<double>& v, int digits) {
  if (!v.has_value()) return kNotRun;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v.value_or(0.0));
  return buf;
}

bool satisfies(double v, const Target& t) {
  if (t.op == "<=") return v <= t.limit;
  if (t.op == ">=") return v >= t.limit;
  if (t.op == "<") return v < t.limit;
  return v > t.limit;
}

}  // namespace

std::string render_report(const std::string& targets, const std::string& dir,
                          const std::vector<std::string>& sections) {
  const std::vector<Section> all = parse_targets(targets);
  for (const auto& want : sections) {
    if (std::none_of(all.begin(), all.end(), [&](const Section& s) { return s.name == want; })) {
      std::vector<std::string> names;
      for (const auto& s : all) names.push_back(s.name);
      InputError e({"<command line>", 0, 0}, "no section '" + want + "' in " + targets);
      if (const std::string m = closest_match(want, names); !m.empty())
        e.add_note("did you mean '" + m + "'?");
      throw e;
    }
  }
  Outputs outputs(dir);
  std::ostringstream out;
  bool first = true;
  for (const auto& s : all) {
    if (!sections.empty() && std::find(sections.begin(), sections.end(), s.name) == sections.end()) continue;
    if (!first) out << "\n";
    first = false;
    const bool with_baseline = !s.baseline_heading.empty();
    out << "**" << s.title << "**\n\n| figure | " << s.value_heading;
    if (with_baseline) out << " | " << s.baseline_heading << " | ratio";
    out << " | target | met |\n|---|---:";
    if (with_baseline) out << "|---:|---:";
    out << "|---|---|\n";
    for (const auto& f : s.figures) {
      const std::optional<double> value = outputs.get(*f.value);
      std::optional<double> baseline;
      if (f.baseline) baseline = outputs.get(*f.baseline);
      std::optional<double> ratio;
      if (value && baseline && *baseline != 0) ratio = *value / *baseline;  // 0: no ratio ("not run")
      std::vector<std::string> cells{f.name, cell(value, f.digits)};
      if (with_baseline) {
        if (f.baseline) {
          cells.push_back(cell(baseline, f.digits));
          cells.push_back(cell(ratio, 2));
        } else {
          cells.insert(cells.end(), {"", ""});
        }
      }
      std::string target;
      bool all_met = true, measured = true;
      for (const auto& t : f.targets) {
        if (!target.empty()) target += "; ";
        target += t.text;
        const std::optional<double> v = t.on_ratio ? ratio : value;
        if (!v) {
          measured = false;
        } else if (!satisfies(*v, t)) {  // on the unrounded figure
          all_met = false;
        }
      }
      if (!f.note.empty()) target += target.empty() ? f.note : " (" + f.note + ")";
      cells.push_back(target);
      cells.push_back(f.targets.empty() ? "" : !measured ? kNotRun : all_met ? "yes" : "no");
      out << "|";
      for (const auto& c : cells) out << " " << c << (c.empty() ? "|" : " |");
      out << "\n";
    }
  }
  return out.str();
}

int report_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string targets = "bench/targets.yaml", dir = "out/bench";
  std::vector<std::string> sections;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      out << "usage: bench_report [--targets FILE] [--dir DIR] [--section NAME]...\n"
             "  prints the benchmark figures of DIR (default out/bench) against the targets of FILE\n"
             "  (default bench/targets.yaml) as Markdown tables; missing outputs make their rows \"not "
             "run\"\n";
      return 0;
    }
    if ((a == "--targets" || a == "--dir" || a == "--section") && i + 1 < args.size()) {
      const std::string& v = args[++i];
      if (a == "--targets")
        targets = v;
      else if (a == "--dir")
        dir = v;
      else
        sections.push_back(v);
      continue;
    }
    const bool known = a == "--targets" || a == "--dir" || a == "--section";
    err << "bench_report: "
        << (known                ? "no value after "
            : a.starts_with("-") ? "unknown option "
                                 : "unexpected argument ")
        << a << " (--help: usage)\n";
    return 1;
  }
  try {
    out << render_report(targets, dir, sections);
    return 0;
  } catch (const InputError& e) {
    err << e.formatted() << "\n";
    return 2;
  }
}

}  // namespace blocksim::bench
