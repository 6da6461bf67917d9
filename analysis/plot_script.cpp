#include "analysis/plot_script.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "util/column_name.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::analysis {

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

// The column `name` of `t` (exactly, or by its name without the unit); an InputError at the header with a
// "did you mean" otherwise. `x` is the x axis, which is no line of its own.
size_t find_column(const Table& t, const std::string& name, std::optional<size_t> x) {
  const auto c = t.find(name);
  if (c && (!x || *c != *x)) return *c;
  InputError err({t.file, 1, 1},
                 c ? "'" + name + "' is the x axis" : "no column '" + name + "' in the header");
  if (!c) {
    std::vector<std::string> bare;
    for (size_t k = 0; k < t.columns(); ++k)
      if (!x || k != *x) bare.push_back(split_unit(t.names[k]).name);
    const std::string guess = closest_match(name, bare);
    if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  }
  throw err;
}

}  // namespace

int picture_height(int rows) {
  return rows <= 1 ? 540 : 110 + 260 * rows;
}

void widen_y_extent(PlotPanel& p, const PlotLine& l, std::span<const double> x, std::span<const double> y) {
  const auto widen = [&](double v) {
    if (l.magnitude) v = std::abs(v);
    if (!std::isfinite(v) || (l.magnitude && v == 0)) return;
    p.data_ymin = p.data_ymin ? std::min(*p.data_ymin, v) : v;
    p.data_ymax = p.data_ymax ? std::max(*p.data_ymax, v) : v;
  };
  if (l.constant) return widen(*l.constant);
  for (size_t r = 0; r < std::min(x.size(), y.size()); ++r)
    if ((!p.xmin || x[r] >= *p.xmin) && (!p.xmax || x[r] <= *p.xmax)) widen(y[r]);
}

ImageFormat image_format_for(const std::string& output) {
  const std::string ext = lower(std::filesystem::path(output).extension().string());
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".svg") return ImageFormat::Svg;
  throw InputError({output, 0, 0},
                   "unsupported image type '" + ext + "': the output must end in .png or .svg");
}

void parse_range(const std::string& text, const std::string& option, const std::string& where,
                 std::optional<double>& lo, std::optional<double>& hi) {
  if (text.empty()) return;
  const size_t colon = text.find(':');
  const auto bad = [&] {
    return InputError({where, 0, 0}, option + " '" + text + "': expected MIN:MAX (either may be left out)");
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

PlotSpec make_plot_spec(const std::vector<PlotInput>& inputs, const PlotOptions& o) {
  PlotSpec spec;
  spec.output = o.output;
  spec.format = image_format_for(o.output);
  spec.title = o.title;
  spec.width = o.width;

  struct Chosen {
    size_t input;
    size_t x, column;
    ColumnName name;
  };
  std::vector<Chosen> chosen;
  std::vector<size_t> per_input(inputs.size(), 0);
  for (size_t f = 0; f < inputs.size(); ++f) {
    const Table& t = inputs[f].table;
    const size_t x = o.x.empty() ? 0 : find_column(t, o.x, std::nullopt);
    const std::vector<std::string>& names = inputs[f].columns.empty() ? o.columns : inputs[f].columns;
    std::vector<size_t> cols;
    if (names.empty()) {
      for (size_t c = 0; c < t.columns(); ++c)
        if (c != x) cols.push_back(c);
    } else {
      for (const auto& name : names) cols.push_back(find_column(t, name, x));
    }
    for (size_t c : cols) chosen.push_back({f, x, c, split_unit(t.names[c])});
    per_input[f] = cols.size();
  }
  if (chosen.empty())
    throw InputError({inputs.empty() ? o.output : inputs[0].table.file, 1, 1}, "no columns to plot");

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
  for (const auto& in : inputs) file_names.push_back(in.table.file);
  file_names = distinct_names(file_names);
  const bool label_per_line = !o.labels.empty() && o.labels.size() == chosen.size();
  if (!o.labels.empty() && !label_per_line) {
    if (o.labels.size() != inputs.size())
      throw InputError({o.output, 0, 0}, "--labels has " + std::to_string(o.labels.size()) +
                                             " entries; give one per line (" + std::to_string(chosen.size()) +
                                             ") or one per file (" + std::to_string(inputs.size()) + ")");
    file_names = o.labels;
  }

  // The axis labels, shared by every panel unless a panel is one quantity (then its own name and unit).
  std::string xlabel = o.xlabel;
  if (xlabel.empty()) {
    const ColumnName xn = split_unit(inputs[0].table.names[chosen[0].x]);
    if (chosen[0].x == 0 && xn.name == "t")
      xlabel = "t [" + (xn.unit.empty() ? std::string("s") : xn.unit) + "]";
    else
      xlabel = xn.unit.empty() ? xn.name : xn.name + " [" + xn.unit + "]";
  }
  std::string ylabel = o.ylabel;
  if (ylabel.empty()) {
    std::string names;
    if (bare_names.size() <= 3)
      for (const auto& n : bare_names) names += (names.empty() ? "" : ", ") + n;
    const std::string unit = common_unit ? *units.begin() : "";
    ylabel = unit.empty() ? names : (names.empty() ? "[" + unit + "]" : names + " [" + unit + "]");
  }

  PlotPanel base;
  parse_range(o.xrange, "--xrange", o.output, base.xmin, base.xmax);
  parse_range(o.yrange, "--yrange", o.output, base.ymin, base.ymax);
  base.xlabel = xlabel;
  base.log_y = o.log_y;
  const auto line_of = [&](size_t i, const std::string& title, int colour) {
    const Chosen& ch = chosen[i];
    const bool ref = is_ref(ch.name.name);
    PlotLine l;
    l.file = inputs[ch.input].table.file;
    l.x_column = ch.x;
    l.column = ch.column;
    l.title = label_per_line ? o.labels[i] : title;
    l.colour = ref ? 0 : colour;
    l.dashed = ref;
    // Zero has no logarithm: on a log axis a signed quantity (an error) is drawn as its magnitude.
    l.magnitude = o.log_y;
    return l;
  };

  if (!o.panels) {
    PlotPanel p = base;
    p.ylabel = ylabel;
    int colour = 0;  // data lines take gnuplot's colours in turn; references are black dashes
    for (size_t i = 0; i < chosen.size(); ++i) {
      const Chosen& ch = chosen[i];
      std::string title;
      if (!o.labels.empty())
        title = per_input[ch.input] > 1 ? file_names[ch.input] + ": " + column_label(ch.name)
                                        : file_names[ch.input];
      else if (inputs.size() == 1)
        title = column_label(ch.name);
      else
        title = file_names[ch.input] + ": " + column_label(ch.name);
      p.lines.push_back(line_of(i, title, is_ref(ch.name.name) ? 0 : ++colour));
    }
    spec.panels.push_back(std::move(p));
  } else {
    // One panel per quantity; a reference joins the panel of the quantity it is the reference of.
    std::vector<std::string> quantities;
    for (const auto& n : bare_names)
      if (!is_ref(n) ||
          std::find(bare_names.begin(), bare_names.end(), n.substr(0, n.size() - 4)) == bare_names.end())
        quantities.push_back(n);
    const auto panel_of = [&](const std::string& n) {
      for (size_t q = 0; q < quantities.size(); ++q)
        if (quantities[q] == n || (is_ref(n) && quantities[q] == n.substr(0, n.size() - 4))) return q;
      return quantities.size();
    };
    for (size_t q = 0; q < quantities.size(); ++q) {
      PlotPanel p = base;
      p.show_key = q == 0;
      bool have_reference = false;
      for (size_t i = 0; i < chosen.size(); ++i) {
        const Chosen& ch = chosen[i];
        if (panel_of(ch.name.name) != q) continue;
        if (p.ylabel.empty())  // the quantity's name and unit (a reference has its quantity's)
          p.ylabel = !o.ylabel.empty()      ? o.ylabel
                     : ch.name.unit.empty() ? quantities[q]
                                            : quantities[q] + " [" + ch.name.unit + "]";
        // Every file may carry the same reference: the legend names it once.
        std::string title = file_names[ch.input];
        if (is_ref(ch.name.name)) {
          title = have_reference ? "" : "reference";
          have_reference = true;
        }
        p.lines.push_back(line_of(i, title, static_cast<int>(ch.input) + 1));
      }
      spec.panels.push_back(std::move(p));
    }
  }
  if (!o.zoom.empty()) {
    PlotPanel z;
    parse_range(o.zoom, "--zoom", o.output, z.xmin, z.xmax);
    // Each panel, then the same panel over the zoom's x range, side by side.
    std::vector<PlotPanel> both;
    for (auto& p : spec.panels) {
      PlotPanel zp = p;
      zp.xmin = z.xmin, zp.xmax = z.xmax;
      zp.show_key = false;
      zp.ylabel.clear();
      both.push_back(std::move(p));
      both.push_back(std::move(zp));
    }
    spec.panels = std::move(both);
    spec.columns = 2;
  }
  // Legend entries are drawn once: the first panel's. Later panels repeat the same lines untitled.
  if (spec.panels.size() > 1)
    for (size_t k = 1; k < spec.panels.size(); ++k)
      if (!spec.panels[k].show_key)
        for (auto& l : spec.panels[k].lines) l.title.clear();
  for (auto& p : spec.panels)
    for (const auto& l : p.lines)
      for (const auto& in : inputs)
        if (in.table.file == l.file) {
          widen_y_extent(p, l, in.table.column(l.x_column), in.table.column(l.column));
          break;
        }
  const int rows = static_cast<int>((spec.panels.size() + static_cast<size_t>(spec.columns) - 1) /
                                    static_cast<size_t>(spec.columns));
  spec.height = o.height > 0 ? o.height : picture_height(rows);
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

namespace {

std::string line_text(const PlotLine& l) {
  std::string g;
  if (l.constant) {
    g = format_number(*l.constant);
  } else {
    // skip 1: the header line; columns are 1-based in gnuplot.
    const std::string y = std::to_string(l.column + 1);
    g = gnuplot_quote(l.file) + " skip 1 using " + std::to_string(l.x_column + 1) + ":" +
        (l.magnitude ? "(abs($" + y + ") > 0 ? abs($" + y + ") : NaN)" : y);
  }
  g += " with lines";
  g += l.colour > 0 ? " linetype " + std::to_string(l.colour) : std::string(" linecolor rgb 'black'");
  if (l.dashed) g += " dashtype 2";
  g += l.title.empty() ? std::string(" notitle") : " title " + gnuplot_quote(l.title);
  return g;
}

std::string plot_command(const PlotPanel& p) {
  std::string g = "plot";
  for (size_t i = 0; i < p.lines.size(); ++i) g += (i ? ", \\\n     " : " ") + line_text(p.lines[i]);
  return g + "\n";
}

std::string limit(const std::optional<double>& v) {
  return v ? format_number(*v) : std::string("*");
}

// Every panel sets its axes in full: a multiplot keeps the settings of the panel before.
std::string axes(const PlotPanel& p) {
  std::string g;
  if (p.xmin || p.xmax)
    g += "set xrange [" + limit(p.xmin) + ":" + limit(p.xmax) + "]\n";
  else
    g += "set autoscale x\nset autoscale xfixmin\nset autoscale xfixmax\n";
  if (p.ymin || p.ymax)
    g += "set yrange [" + limit(p.ymin) + ":" + limit(p.ymax) + "]\n";
  else
    g += "set autoscale y\n";
  // A linear axis gets room above and below the data, so that a reference on the axis's end is not hidden
  // by the border; on a log axis that room would be whole decades.
  if (p.log_y)
    g += "set logscale y\nset format y '%.0e'\nset offsets 0, 0, 0, 0\n";
  else
    g += "unset logscale y\nset format y '% h'\nset offsets 0, 0, graph 0.05, graph 0.05\n";
  if (p.log_x) g += "set logscale x\nset format x '%g'\n";
  return g;
}

// gnuplot's tick step for an axis of length `range` (quantize_normal_tics in its axis.c, guide 20): 1, 2 or 5
// times a power of ten, giving between about 4 and 10 ticks.
double tick_step(double range) {
  const double power = std::pow(10.0, std::floor(std::log10(range)));
  const double xnorm = range / power;
  const double posns = 20 / xnorm;
  if (posns > 40) return 0.05 * power;
  if (posns > 20) return 0.1 * power;
  if (posns > 10) return 0.2 * power;
  if (posns > 4) return 0.5 * power;
  if (posns > 2) return power;
  if (posns > 0.5) return 2 * power;
  return std::ceil(xnorm) * power;
}

// Characters in the widest y tick label gnuplot writes for `p`: its ticks under axes()' format ('% h' is
// '% g' in noenhanced text; a log axis's '%.0e' is "1e+03"), over its y limits or, where those are
// automatic, its data extent with the 5 % offsets, widened to whole ticks as autoscale does. Without either:
// 5 ("-1000", what the 78 px minimum holds).
size_t ytick_chars(const PlotPanel& p) {
  if (p.log_y) return 5;
  const std::optional<double> lo = p.ymin ? p.ymin : p.data_ymin, hi = p.ymax ? p.ymax : p.data_ymax;
  if (!lo || !hi) return 5;
  double a = *lo, b = *hi;
  if (!(b > a)) {  // a constant: gnuplot widens a flat range by 1 % of its value, or by 1 at zero
    const double d = a == 0 ? 1 : 0.01 * std::abs(a);
    a -= d, b += d;
  }
  const double pad = 0.05 * (b - a);
  if (!p.ymin) a -= pad;
  if (!p.ymax) b += pad;
  const double step = tick_step(b - a);
  const double first = (p.ymin ? std::ceil(a / step - 1e-9) : std::floor(a / step + 1e-9));
  const double last = (p.ymax ? std::floor(b / step + 1e-9) : std::ceil(b / step - 1e-9));
  size_t widest = 1;
  for (double k = first; k <= last && k - first < 100; ++k) {
    char text[32];
    const double v = std::abs(k) < 1e-9 ? 0.0 : k * step;  // 0, not 1e-17, at the origin
    widest = std::max(widest, static_cast<size_t>(std::snprintf(text, sizeof text, "% g", v)));
  }
  return widest;
}

// The room in pixels left of a panel's axis, from the picture's edge or the panel beside: gnuplot reserves
// about 9 px a tick label character at font 11 (measured on pngcairo: each character more moves the y label
// 9 px further out), then puts the y label's centre 22 px beyond the axis and the tick labels, and the
// label's line needs 10 px more to the edge; without a y label, 22 px keep the tick labels off the panel
// beside. At least 78 (five-character ticks and a label).
double left_room_px(const PlotPanel& p) {
  const double ticks = 9.0 * static_cast<double>(ytick_chars(p));
  return std::max(78.0, ticks + (p.ylabel.empty() ? 22 : 32));
}

bool has_titles(const PlotPanel& p) {
  return std::any_of(p.lines.begin(), p.lines.end(), [](const PlotLine& l) { return !l.title.empty(); });
}

}  // namespace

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
  // One multiplot of equal panels (one panel is a multiplot of one). The space above them holds the title and
  // then the legend, the space below the x label; all in pixels, turned into the screen fractions gnuplot's
  // layout takes.
  const int cols = std::max(1, s.columns);
  const int rows =
      static_cast<int>((s.panels.size() + static_cast<size_t>(cols) - 1) / static_cast<size_t>(cols));
  // gnuplot fits as many legend entries in a row as the panel's width takes: about 7 px a character and
  // 50 px for the sample line; the rows that makes decide the space above the panels.
  const double W = s.width, H = s.height;
  size_t entries = 0, longest = 1;
  for (const auto& p : s.panels)
    if (p.show_key)
      for (const auto& l : p.lines)
        if (!l.title.empty()) ++entries, longest = std::max(longest, l.title.size());
  // The first column's room is the left margin, the others' the spacing between columns.
  double left_px = 78, gap_px = 78;
  for (size_t k = 0; k < s.panels.size(); ++k) {
    double& room = k % static_cast<size_t>(cols) == 0 ? left_px : gap_px;
    room = std::max(room, left_room_px(s.panels[k]));
  }
  const double panel_px = (W - left_px - 22 - gap_px * (cols - 1)) / cols;
  const size_t fit =
      static_cast<size_t>(std::max(1.0, std::floor(panel_px / (7.0 * static_cast<double>(longest) + 50))));
  const size_t per_row = std::min(std::max<size_t>(entries, 1), fit);
  const int key_rows = static_cast<int>((entries + per_row - 1) / per_row);
  const bool any_panel_title =
      std::any_of(s.panels.begin(), s.panels.end(), [](const PlotPanel& p) { return !p.title.empty(); });
  const double title_px = s.title.empty() ? 8 : 34;
  const double key_px = key_rows ? 20.0 * key_rows + 14 : 0;
  const double panel_title_px = any_panel_title ? 24 : 4;
  const double top = 1 - (title_px + key_px + panel_title_px) / H;
  const auto frac = [](double v) { return format_number(std::round(v * 10000) / 10000); };
  g += "set grid\n";
  g += "set multiplot layout " + std::to_string(rows) + "," + std::to_string(cols) + " rowsfirst margins " +
       frac(left_px / W) + "," + frac(1 - 22 / W) + "," + frac(50 / H) + "," + frac(top) + " spacing " +
       frac((cols > 1 ? gap_px : 0) / W) + "," + frac((panel_title_px + 48) / H) + "\n";
  for (size_t k = 0; k < s.panels.size(); ++k) {
    const PlotPanel& p = s.panels[k];
    const int row = static_cast<int>(k) / cols;
    if (k == 0 && !s.title.empty())
      g += "set label 1001 " + gnuplot_quote(s.title) + " at screen 0.5," + frac(1 - 18 / H) +
           " center font ',13'\n";
    g += p.title.empty() ? std::string("unset title\n") : "set title " + gnuplot_quote(p.title) + "\n";
    g += "set xlabel " + gnuplot_quote(row == rows - 1 ? p.xlabel : "") + "\n";
    g += "set ylabel " + gnuplot_quote(p.ylabel) + "\n";
    if (p.show_key && has_titles(p))
      g += "set key at screen 0.5," + frac(1 - title_px / H) + " center top horizontal box maxcols " +
           std::to_string(per_row) + " width 1\n";
    else
      g += "unset key\n";
    g += axes(p);
    g += plot_command(p);
    if (k == 0 && !s.title.empty()) g += "unset label 1001\n";
  }
  g += "unset multiplot\nunset output\n";
  return g;
}

}  // namespace blocksim::analysis
