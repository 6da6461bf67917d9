#include "analysis/plot_script.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "analysis/column_name.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::metrics {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Shortest trailing part of each path (without extension) that tells all the files apart.
std::vector<std::string> distinct_names(const std::vector<std::string>& paths) {
  std::vector<std::vector<std::string>> parts;  // components, last first, extension dropped
  for (const auto& p : paths) {
    const std::filesystem::path path = std::filesystem::path(p).lexically_normal();
    std::vector<std::string> comps;
    comps.push_back(path.stem().string());
    for (auto dir = path.parent_path(); !dir.empty() && dir.has_filename(); dir = dir.parent_path())
      comps.push_back(dir.filename().string());
    parts.push_back(std::move(comps));
  }
  std::vector<std::string> names(paths.size());
  for (size_t depth = 1;; ++depth) {
    bool more = false;
    for (size_t i = 0; i < paths.size(); ++i) {
      std::string n;
      const size_t d = std::min(depth, parts[i].size());
      for (size_t k = d; k-- > 0;) n += parts[i][k] + (k ? "/" : "");
      names[i] = n;
      more = more || depth < parts[i].size();
    }
    const std::set<std::string> unique(names.begin(), names.end());
    if (unique.size() == names.size() || !more) return names;
  }
}

bool is_ref(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, "_ref") == 0;
}

// "MIN:MAX" with either side empty (automatic), as gnuplot's set xrange [MIN:MAX]. Errors name the option
// (like the other option errors here, at the output file).
void parse_range(const std::string& text, const char* option, const std::string& output,
                 std::optional<double>& lo, std::optional<double>& hi) {
  if (text.empty()) return;
  const size_t colon = text.find(':');
  const auto bad = [&] {
    return InputError({output, 0, 0},
                      std::string(option) + " '" + text + "': expected MIN:MAX (either may be left out)");
  };
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos) throw bad();
  const auto part = [&](const std::string& p, std::optional<double>& out) {
    if (p.empty()) return;
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(p, &used);
    } catch (const std::exception&) {
      throw bad();
    }
    if (used != p.size() || !std::isfinite(v)) throw bad();
    out = v;
  };
  part(text.substr(0, colon), lo);
  part(text.substr(colon + 1), hi);
  if (lo && hi && !(*lo < *hi)) throw bad();
}

}  // namespace

ImageFormat image_format_for(const std::string& output) {
  const std::string ext = lower(std::filesystem::path(output).extension().string());
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".svg") return ImageFormat::Svg;
  throw InputError({output, 0, 0},
                   "unsupported image type '" + ext + "': the output must end in .png or .svg");
}

PlotSpec make_plot_spec(const std::vector<Table>& tables, const PlotOptions& o) {
  PlotSpec spec;
  spec.output = o.output;
  spec.format = image_format_for(o.output);
  spec.title = o.title;
  spec.width = o.width;
  spec.height = o.height;

  struct Chosen {
    size_t file;
    size_t column;
    ColumnName name;
  };
  std::vector<Chosen> chosen;
  std::vector<size_t> per_file(tables.size(), 0);
  for (size_t f = 0; f < tables.size(); ++f) {
    const Table& t = tables[f];
    std::vector<size_t> cols;
    if (o.columns.empty()) {
      for (size_t c = 1; c < t.columns(); ++c) cols.push_back(c);
    } else {
      for (const auto& name : o.columns) {
        const auto c = t.find(name);
        if (!c || *c == 0) {
          InputError err({t.file, 1, 1}, "no column '" + name + "' in the header");
          std::vector<std::string> bare;
          for (size_t k = 1; k < t.columns(); ++k) bare.push_back(split_unit(t.names[k]).name);
          const std::string guess = closest_match(name, bare);
          if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
          throw err;
        }
        cols.push_back(*c);
      }
    }
    for (size_t c : cols) chosen.push_back({f, c, split_unit(t.names[c])});
    per_file[f] = cols.size();
  }
  if (chosen.empty())
    throw InputError({tables.empty() ? o.output : tables[0].file, 1, 1}, "no columns to plot");

  std::set<std::string> units;
  std::vector<std::string> bare_names;  // distinct, in order
  for (const auto& ch : chosen) {
    units.insert(ch.name.unit);
    if (std::find(bare_names.begin(), bare_names.end(), ch.name.name) == bare_names.end())
      bare_names.push_back(ch.name.name);
  }
  const bool common_unit = units.size() == 1;
  auto column_label = [&](const ColumnName& n) {
    return common_unit || n.unit.empty() ? n.name : n.name + " [" + n.unit + "]";
  };

  std::vector<std::string> file_names;
  for (const auto& t : tables) file_names.push_back(t.file);
  file_names = distinct_names(file_names);
  if (!o.labels.empty()) {
    if (o.labels.size() == chosen.size()) {
      file_names.clear();
    } else if (o.labels.size() == tables.size()) {
      file_names = o.labels;
    } else {
      throw InputError({o.output, 0, 0}, "--labels has " + std::to_string(o.labels.size()) +
                                             " entries; give one per line (" + std::to_string(chosen.size()) +
                                             ") or one per file (" + std::to_string(tables.size()) + ")");
    }
  }

  for (size_t i = 0; i < chosen.size(); ++i) {
    const Chosen& ch = chosen[i];
    PlotLine line{tables[ch.file].file, ch.column, "", is_ref(ch.name.name)};
    if (!o.labels.empty() && file_names.empty()) {
      line.title = o.labels[i];
    } else if (!o.labels.empty()) {
      line.title =
          per_file[ch.file] > 1 ? file_names[ch.file] + ": " + column_label(ch.name) : file_names[ch.file];
    } else if (tables.size() == 1) {
      line.title = column_label(ch.name);
    } else {
      line.title = file_names[ch.file] + ": " + column_label(ch.name);
    }
    spec.lines.push_back(std::move(line));
  }

  parse_range(o.xrange, "--xrange", o.output, spec.xmin, spec.xmax);
  parse_range(o.yrange, "--yrange", o.output, spec.ymin, spec.ymax);
  if (!o.xlabel.empty()) {
    spec.xlabel = o.xlabel;
  } else {
    const std::string t_unit = split_unit(tables[0].names[0]).unit;
    spec.xlabel = "t [" + (t_unit.empty() ? std::string("s") : t_unit) + "]";
  }
  if (!o.ylabel.empty()) {
    spec.ylabel = o.ylabel;
  } else {
    std::string names;
    if (bare_names.size() <= 3)
      for (const auto& n : bare_names) names += (names.empty() ? "" : ", ") + n;
    const std::string unit = common_unit ? *units.begin() : "";
    spec.ylabel = unit.empty() ? names : (names.empty() ? "[" + unit + "]" : names + " [" + unit + "]");
  }
  return spec;
}

std::string gnuplot_quote(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    if (c == '\'')
      q += "''";
    else if (c == '\n')
      q += ' ';  // a newline would end the command
    else
      q += c;
  }
  return q + "'";
}

std::string gnuplot_script(const PlotSpec& s) {
  const std::string size = std::to_string(s.width) + "," + std::to_string(s.height);
  std::string g = "# written by blocksim plot\n";
  if (s.format == ImageFormat::Png) {
    g += "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n";
    g += "  set terminal pngcairo size " + size + " noenhanced font 'sans,11' linewidth 1.5\n";
    g += "} else {\n";
    g += "  set terminal png size " + size + " noenhanced\n";
    g += "}\n";
  } else {
    g +=
        "set terminal svg size " + size + " noenhanced font 'sans,11' linewidth 1.5 background rgb 'white'\n";
  }
  g += "set output " + gnuplot_quote(s.output) + "\n";
  g += "set datafile separator ','\n";
  if (!s.title.empty()) g += "set title " + gnuplot_quote(s.title) + "\n";
  g += "set xlabel " + gnuplot_quote(s.xlabel) + "\n";
  if (!s.ylabel.empty()) g += "set ylabel " + gnuplot_quote(s.ylabel) + "\n";
  g += "set grid\n";
  // Above the plot, in rows: the plot keeps the full width however many lines, and nothing is hidden.
  g += "set key outside top center horizontal box width 1\n";
  g += "set autoscale xfixmin\nset autoscale xfixmax\n";
  const auto limit = [](const std::optional<double>& v) { return v ? format_number(*v) : std::string("*"); };
  if (s.xmin || s.xmax) g += "set xrange [" + limit(s.xmin) + ":" + limit(s.xmax) + "]\n";
  if (s.ymin || s.ymax) g += "set yrange [" + limit(s.ymin) + ":" + limit(s.ymax) + "]\n";
  g += "plot";
  int colour = 0;  // data lines take gnuplot's colours in turn; references are black dashes
  for (size_t i = 0; i < s.lines.size(); ++i) {
    const PlotLine& l = s.lines[i];
    g += i ? ", \\\n     " : " ";
    // skip 1: the header line; columns are 1-based in gnuplot.
    g += gnuplot_quote(l.file) + " skip 1 using 1:" + std::to_string(l.column + 1) + " with lines";
    g += l.dashed ? " linecolor rgb 'black' dashtype 2" : " linetype " + std::to_string(++colour);
    g += " title " + gnuplot_quote(l.title);
  }
  g += "\nunset output\n";
  return g;
}

}  // namespace blocksim::metrics
