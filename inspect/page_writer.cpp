#include "inspect/page_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <map>

#include "inspect/json_text.hpp"
#include "inspect/page_assets.hpp"
#include "logio/log_reader.hpp"
#include "tuning/output.hpp"
#include "util/column_name.hpp"
#include "util/csv_table.hpp"
#include "util/input_error.hpp"

namespace blocksim::inspect {

namespace {

std::string string_array(const std::vector<std::string>& cells) {
  std::string out = "[";
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + json_string(cells[i]);
  return out + "]";
}

std::string scope_json(const ScopeSource& s, const PageOptions& o) {
  const Table table = read_log_table(s.path);
  const Envelope e = envelope_of(table, o.resolution);
  std::string out = "{\"name\":" + json_string(s.scope) + ",\"file\":" + json_string(s.path) +
                    (o.served_id ? ",\"src\":" + json_string(o.served_id(s)) : std::string()) +
                    ",\"rows\":" + std::to_string(table.rows) + ",\"reduced\":" + (e.reduced ? "true" : "false") +
                    ",\"t\":\"" + base64_f64(e.t) + "\",\"columns\":[";
  std::size_t k = 0;
  for (std::size_t c = 0; c < table.columns(); ++c) {
    if (c == table.time_index) continue;
    const ColumnName cn = split_unit(table.names[c]);
    out += (k ? ",{" : "{") + std::string("\"name\":") + json_string(cn.name) + ",\"unit\":" + json_string(cn.unit) +
           ",\"header\":" + json_string(table.names[c]) + ",\"y\":\"" + base64_f32(e.columns[k]) + "\"}";
    ++k;
  }
  return out + "]}";
}

std::string runs_json(const Sources& sources, const PageOptions& o) {
  // runs by name (a run before the runs in its subfolders: runs/pid, runs/pid/cartesian), scopes in file order
  std::map<std::string, std::vector<const ScopeSource*>> by_run;
  for (const auto& s : sources.scopes) by_run[s.run].push_back(&s);
  std::vector<std::string> order;
  for (const auto& [run, scopes] : by_run) order.push_back(run);
  std::string out = "[";
  for (std::size_t r = 0; r < order.size(); ++r) {
    out += (r ? ",{" : "{") + std::string("\"name\":") + json_string(order[r]) + ",\"scopes\":[";
    const auto& scopes = by_run[order[r]];
    for (std::size_t i = 0; i < scopes.size(); ++i) out += (i ? "," : "") + scope_json(*scopes[i], o);
    out += "]}";
  }
  return out + "]";
}

std::string metrics_json(const std::string& path) {
  const auto rows = read_csv_cells(path);
  std::string out = "{\"file\":" + json_string(path) + ",\"header\":" +
                    string_array(rows.empty() ? std::vector<std::string>{} : rows.front()) + ",\"rows\":[";
  for (std::size_t r = 1; r < rows.size(); ++r) out += (r > 1 ? "," : "") + string_array(rows[r]);
  return out + "]}";
}

// best.yaml: a map from parameter to value (tuning/ writes it; the user may have edited it)
std::string params_json(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError({path, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root.IsMap()) throw InputError({path, 1, 1}, "expected a map of tuned parameters to their values");
  std::string out = "[";
  bool first = true;
  for (const auto& kv : root) {
    if (!kv.second.IsScalar())
      throw InputError({path, kv.second.Mark().line + 1, kv.second.Mark().column + 1},
                       "expected a number for '" + kv.first.Scalar() + "'");
    out += (first ? "[" : ",[") + json_string(kv.first.Scalar()) + "," + json_string(kv.second.Scalar()) + "]";
    first = false;
  }
  return out + "]";
}

std::string convergence_json(const std::string& path) {
  const Table t = read_csv_table(path, FirstColumn::Any);
  std::string out = "{\"header\":" + string_array(t.names) + ",\"columns\":[";
  for (std::size_t c = 0; c < t.columns(); ++c) {
    out += c ? ",[" : "[";
    const auto col = t.column(c);
    for (std::size_t r = 0; r < col.size(); ++r) out += (r ? "," : "") + json_number(col[r]);
    out += "]";
  }
  return out + "]}";
}

std::string tunings_json(const Sources& sources) {
  std::string out = "[";
  for (std::size_t i = 0; i < sources.tunings.size(); ++i) {
    const auto& t = sources.tunings[i];
    out += (i ? ",{" : "{") + std::string("\"name\":") + json_string(t.name) +
           ",\"params\":" + (t.best_yaml.empty() ? "[]" : params_json(t.best_yaml)) +
           ",\"convergence\":" + (t.convergence_csv.empty() ? "null" : convergence_json(t.convergence_csv)) + "}";
  }
  return out + "]";
}

// A source map comment makes a browser with its developer tools open look for a file that is not there.
std::string without_source_map(std::string_view text) {
  std::string s(text);
  for (const char* marker : {"//# sourceMappingURL=", "/*# sourceMappingURL="}) {
    const auto at = s.find(marker);
    if (at == std::string::npos) continue;
    auto end = s.find('\n', at);
    if (std::string_view(marker).starts_with("/*")) end = s.find("*/", at) + 2;
    s.erase(at, end == std::string::npos ? std::string::npos : end - at);
  }
  return s;
}

// Replaces the first `marker` at or after `from`; returns where the inserted text ends, so that no text
// inserted (dygraphs, the user's data) is ever searched for a marker.
std::size_t replace_marker(std::string& page, std::size_t from, std::string_view marker, std::string_view text) {
  const auto at = page.find(marker, from);
  if (at == std::string::npos) throw std::logic_error("inspector.html has no " + std::string(marker) + " in its place");
  page.replace(at, marker.size(), text);
  return at + text.size();
}

}  // namespace

std::string window_json(const Table& table, double t0, double t1, std::size_t resolution) {
  const auto time = table.time();
  std::size_t first = static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), t0) - time.begin());
  std::size_t last = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t1) - time.begin());
  if (first > 0) --first;
  if (last < table.rows) ++last;
  if (first > last) first = last;
  const Envelope e = envelope_of(table, first, last, resolution);
  std::string out = "{\"rows\":" + std::to_string(last - first) + ",\"reduced\":" + (e.reduced ? "true" : "false") +
                    ",\"t\":\"" + base64_f64(e.t) + "\",\"columns\":[";
  for (std::size_t k = 0; k < e.columns.size(); ++k) out += (k ? ",\"" : "\"") + base64_f32(e.columns[k]) + "\"";
  return out + "]}";
}

std::string page_data_json(const Sources& sources, const PageOptions& o) {
  std::string metrics = "[";
  for (std::size_t i = 0; i < sources.metrics.size(); ++i) metrics += (i ? "," : "") + metrics_json(sources.metrics[i]);
  metrics += "]";
  return "{\"title\":" + json_string(o.title) + ",\"resolution\":" + std::to_string(o.resolution) +
         ",\"serve\":" + (o.served_id ? "true" : "false") +
         ",\"runs\":" + runs_json(sources, o) + ",\"metrics\":" + metrics + ",\"tunings\":" + tunings_json(sources) +
         "}";
}

std::string page_html(const Sources& sources, const PageOptions& o) {
  std::string page(page_asset("inspector.html"));
  const std::string data = page_data_json(sources, o);
  std::string title;
  for (const char c : o.title) {
    if (c == '<') title += "&lt;";
    else if (c == '&') title += "&amp;";
    else title += c;
  }
  // in the order the markers appear in inspector.html
  std::size_t at = replace_marker(page, 0, "@TITLE@", title);
  at = replace_marker(page, at, "/*@DYGRAPH_CSS@*/", without_source_map(page_asset("dygraph.min.css")));
  at = replace_marker(page, at, "/*@INSPECTOR_CSS@*/", page_asset("inspector.css"));
  at = replace_marker(page, at, "/*@DYGRAPH_JS@*/", without_source_map(page_asset("dygraph.min.js")));
  at = replace_marker(page, at, "@DATA@", data);
  replace_marker(page, at, "/*@INSPECTOR_JS@*/", page_asset("inspector.js"));
  return page;
}

void write_page(const Sources& sources, const PageOptions& o, const std::string& out) {
  tuning::write_file_atomic(out, page_html(sources, o));
}

}  // namespace blocksim::inspect
