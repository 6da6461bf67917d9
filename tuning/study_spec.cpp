#include "tuning/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "util/number_format.hpp"
#include "util/yaml_util.hpp"

namespace blocksim::tuning {

const std::vector<std::string> kNoteSections = {"links",      "parameters", "worse",    "ordering",
                                                "robustness", "cartesian",  "tracking", "margins", "end"};

std::string expand(const std::string& text, int link, const std::string& id) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text.compare(k, 3, "{i}") == 0) {
      out += std::to_string(link);
      k += 2;
    } else if (!id.empty() && text.compare(k, 4, "{id}") == 0) {
      out += id;
      k += 3;
    } else {
      out += text[k];
    }
  }
  return out;
}

const StudyEntry* find_entry(const StudySpec& s, const std::string& id) {
  for (const auto* list : {&s.controllers, &s.yardsticks})
    for (const auto& e : *list)
      if (e.id == id) return &e;
  return nullptr;
}

namespace {

namespace fs = std::filesystem;

class Parser {
 public:
  explicit Parser(const std::string& path) : file_(path) {}

  StudySpec parse() {
    s_.file = file_;
    s_.root_loc = {file_, 1, 1};
    const YAML::Node root = load_yaml_file(file_, "a study file");
    require_map(root, file_, "a study file");
    check_keys(root, file_,
               {"study", "title", "setup", "notes", "links", "reference", "controllers", "yardsticks",
                "signals", "torque_limit", "chattering", "lower_bound", "cartesian", "tracking", "margins", "robustness",
                "figures", "quick", "description"},
               "a study file");
    const SourceLoc top = s_.root_loc;
    s_.study = root["study"] ? yaml_string(root["study"], file_, "study") : fs::path(file_).stem().string();
    if (root["study"]) check_id(s_.study, loc(root["study"]), "study");
    if (root["title"]) s_.title = yaml_string(root["title"], file_, "title");
    if (s_.title.empty()) s_.title = s_.study;
    if (root["setup"]) s_.setup = yaml_string(root["setup"], file_, "setup");
    if (root["links"]) {
      s_.links = static_cast<int>(whole(root["links"], "links", 1, 6));
    }
    if (!root["controllers"])
      throw InputError(top, "the study has no 'controllers' (the rows of its tables)");
    s_.controllers = entries(root["controllers"], "controllers", false);
    if (root["yardsticks"]) s_.yardsticks = entries(root["yardsticks"], "yardsticks", true);
    if (root["reference"]) parse_reference(root["reference"]);
    if (!root["signals"])
      throw InputError(top, "the study has no 'signals' (where position and torque are in the scope files)");
    parse_signals(root["signals"]);
    if (root["torque_limit"]) {
      const YAML::Node n = root["torque_limit"];
      s_.torque_limit = numbers(n, "torque_limit");
      if (static_cast<int>(s_.torque_limit.size()) != s_.links)
        throw InputError(loc(n), "torque_limit has " + std::to_string(s_.torque_limit.size()) +
                                     " values for " + std::to_string(s_.links) + " links (one per link)");
      for (std::size_t k = 0; k < s_.torque_limit.size(); ++k)
        if (!(s_.torque_limit[k] > 0)) throw InputError(loc(n[k]), "a torque limit must be > 0");
    }
    if (const YAML::Node n = root["chattering"]) {
      require_map(n, file_, "chattering");
      check_keys(n, file_, {"threshold"}, "chattering");
      if (n["threshold"]) {
        s_.chattering_threshold = number(n["threshold"], "threshold");
        if (!(s_.chattering_threshold > 0)) throw InputError(loc(n["threshold"]), "threshold must be > 0");
      }
    }
    if (root["lower_bound"]) parse_lower_bound(root["lower_bound"]);
    if (root["cartesian"]) parse_cartesian(root["cartesian"]);
    if (root["tracking"]) parse_tracking(root["tracking"]);
    if (root["margins"]) parse_margins(root["margins"]);
    if (root["robustness"]) parse_robustness(root["robustness"]);
    set_figure_defaults();
    if (root["figures"]) parse_figures(root["figures"]);
    if (const YAML::Node n = root["quick"]) {
      require_map(n, file_, "quick");
      check_keys(n, file_, {"particles", "iterations"}, "quick");
      if (n["particles"]) s_.quick_particles = whole(n["particles"], "particles", 1, 100000);
      if (n["iterations"]) s_.quick_iterations = whole(n["iterations"], "iterations", 1, 10000000);
    }
    if (const YAML::Node n = root["notes"]) {
      if (n.IsScalar()) {
        s_.notes["end"] = n.Scalar();
      } else {
        require_map(n, file_, "notes");
        check_keys(n, file_, kNoteSections, "notes");
        for (const auto& kv : n) s_.notes[kv.first.Scalar()] = yaml_string(kv.second, file_, "a note");
      }
    }
    return std::move(s_);
  }

 private:
  SourceLoc loc(const YAML::Node& n) const { return loc_of(n, file_); }
  double number(const YAML::Node& n, const std::string& what) const { return yaml_number(n, file_, what); }
  std::string str(const YAML::Node& n, const std::string& what) const { return yaml_string(n, file_, what); }
  bool boolean(const YAML::Node& n, const std::string& what) const {
    const std::string b = str(n, what);
    if (b != "true" && b != "false") throw InputError(loc(n), what + " must be true or false");
    return b == "true";
  }

  std::uint64_t whole(const YAML::Node& node, const std::string& what, std::uint64_t lo, std::uint64_t hi) {
    return yaml_whole(node, file_, what, lo, hi);
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& what) {
    if (!n.IsSequence() || n.size() == 0)
      throw InputError(loc(n), what + " must be a non-empty list of numbers");
    std::vector<double> out;
    for (const auto& v : n) out.push_back(number(v, what + " entry"));
    return out;
  }

  std::vector<std::string> strings(const YAML::Node& n, const std::string& what) {
    if (!n.IsSequence()) throw InputError(loc(n), what + " must be a list");
    std::vector<std::string> out;
    for (const auto& v : n) out.push_back(str(v, what + " entry"));
    return out;
  }

  static void check_id(const std::string& id, const SourceLoc& l, const std::string& what) {
    bool ok = !id.empty();
    for (const char c : id)
      ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                  c == '-' || c == '.');
    if (!ok || id == "." || id == "..")
      throw InputError(l, what + " '" + id + "' must be a folder name (letters, digits, _ - .)");
  }

  // A file named in the study, relative to it; it must exist.
  std::string path(const YAML::Node& n, const std::string& what) {
    const std::string given = str(n, what);
    const fs::path p(given);
    const std::string resolved =
        (p.is_absolute() ? p : fs::path(file_).parent_path() / p).lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec))
      throw InputError(loc(n), what + " file '" + given + "' not found (looked for " + resolved + ")");
    return resolved;
  }

  std::vector<StudyEntry> entries(const YAML::Node& n, const std::string& what, bool yardstick) {
    if (!n.IsSequence() || n.size() == 0)
      throw InputError(loc(n), what + " must be a non-empty list of {name, id, tune, diagram" +
                                   (yardstick ? ", role}" : ", sweep}"));
    std::vector<StudyEntry> out;
    for (const auto& c : n) {
      const std::string one = yardstick ? "a yardstick" : "a controller";
      require_map(c, file_, one);
      if (yardstick)
        check_keys(c, file_, {"name", "id", "tune", "diagram", "sweep", "role"}, one);
      else
        check_keys(c, file_, {"name", "id", "tune", "diagram", "sweep"}, one);
      StudyEntry e;
      e.loc = loc(c);
      for (const char* key : {"name", "id", "tune", "diagram"})
        if (!c[key]) throw InputError(e.loc, one + " needs '" + key + "'");
      e.name = str(c["name"], "name");
      e.id = str(c["id"], "id");
      e.id_loc = loc(c["id"]);
      check_id(e.id, e.id_loc, "id");
      if (const StudyEntry* other = find_entry(s_, e.id); other || !ids_.insert(e.id).second) {
        InputError err(e.id_loc, "id '" + e.id + "' is used twice");
        for (const auto& o : out)
          if (o.id == e.id) err.add_note("first used at " + to_string(o.id_loc));
        if (other) err.add_note("first used at " + to_string(other->id_loc));
        throw err;
      }
      if (!names_.insert(e.name).second)
        throw InputError(loc(c["name"]), "name '" + e.name + "' is used twice");
      e.tune = path(c["tune"], "tune");
      e.diagram = path(c["diagram"], "diagram");
      if (c["sweep"]) e.sweep = path(c["sweep"], "sweep");
      if (c["role"]) {
        e.role = str(c["role"], "role");
        if (e.role != "open_loop") {
          InputError err(loc(c["role"]), "unknown role '" + e.role + "' (open_loop)");
          const std::string guess = closest_match(e.role, {"open_loop"});
          if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
          throw err;
        }
        for (const auto& o : out)
          if (o.role == e.role)
            throw InputError(loc(c["role"]), "only one yardstick may have role " + e.role);
      }
      out.push_back(std::move(e));
    }
    return out;
  }

  void parse_reference(const YAML::Node& n) {
    StudyReference r;
    r.loc = loc(n);
    if (n.IsScalar()) {
      r.file = path(n, "reference");
    } else {
      require_map(n, file_, "reference");
      check_keys(n, file_, {"file", "label", "tables"}, "reference");
      if (!n["file"]) throw InputError(r.loc, "reference needs 'file' (a CSV: controller,link,<metrics>)");
      r.file = path(n["file"], "reference");
      if (n["label"]) r.label = str(n["label"], "label");
      if (n["tables"]) {
        r.tables = strings(n["tables"], "tables");
        if (static_cast<int>(r.tables.size()) != s_.links)
          throw InputError(loc(n["tables"]), "tables has " + std::to_string(r.tables.size()) +
                                                 " entries for " + std::to_string(s_.links) +
                                                 " links (one per link)");
      }
    }
    s_.reference = std::move(r);
  }

  StudySignal signal(const YAML::Node& n, const std::string& what, bool with_reference) {
    require_map(n, file_, what);
    if (with_reference)
      check_keys(n, file_, {"file", "column", "reference"}, what);
    else
      check_keys(n, file_, {"file", "column"}, what);
    StudySignal s;
    s.loc = loc(n);
    for (const char* key : {"file", "column"})
      if (!n[key]) throw InputError(s.loc, what + " needs '" + key + "'");
    s.file = str(n["file"], "file");
    s.column = str(n["column"], "column");
    if (with_reference) {
      if (!n["reference"]) throw InputError(s.loc, what + " needs 'reference' (the column of its reference)");
      s.reference = str(n["reference"], "reference");
    }
    return s;
  }

  void parse_signals(const YAML::Node& n) {
    require_map(n, file_, "signals");
    check_keys(n, file_, {"position", "torque", "error"}, "signals");
    for (const char* key : {"position", "torque"})
      if (!n[key]) throw InputError(loc(n), std::string("signals needs '") + key + "'");
    s_.position = signal(n["position"], "the position signal", true);
    s_.torque = signal(n["torque"], "the torque signal", false);
    if (n["error"]) {
      s_.error = signal(n["error"], "the error signal", false);
      s_.has_error_signal = true;
    }
  }

  void parse_lower_bound(const YAML::Node& n) {
    require_map(n, file_, "lower_bound");
    check_keys(n, file_, {"model", "joints", "step", "t_end", "dt", "q_lo", "q_hi", "qd_max", "grid"},
               "lower_bound");
    StudyLowerBound b;
    b.loc = loc(n);
    for (const char* key : {"model", "q_lo", "q_hi", "qd_max"})
      if (!n[key]) throw InputError(b.loc, std::string("lower_bound needs '") + key + "'");
    b.model = path(n["model"], "model");
    if (n["joints"]) b.joints = static_cast<int>(whole(n["joints"], "joints", 1, 6));
    if (n["step"]) b.step = number(n["step"], "step");
    if (n["t_end"]) b.t_end = number(n["t_end"], "t_end");
    if (n["dt"]) b.dt = number(n["dt"], "dt");
    if (!(b.t_end > 0)) throw InputError(loc(n["t_end"]), "t_end must be > 0");
    if (!(b.dt > 0 && b.dt <= b.t_end)) {
      if (n["dt"]) throw InputError(loc(n["dt"]), "dt must be in (0, t_end]");
      // dt is the default, so t_end is what was written too short (and is there: the default t_end fits).
      throw InputError(loc(n["t_end"]), "t_end must be at least dt (by default " + format_number(b.dt) +
                                            "); give lower_bound a smaller dt");
    }
    if (n["grid"]) b.grid = static_cast<int>(whole(n["grid"], "grid", 2, 1000));
    b.q_lo = numbers(n["q_lo"], "q_lo");
    b.q_hi = numbers(n["q_hi"], "q_hi");
    b.qd_max = numbers(n["qd_max"], "qd_max");
    const std::size_t j = b.joints > 0 ? static_cast<std::size_t>(b.joints) : b.q_lo.size();
    for (const char* key : {"q_lo", "q_hi", "qd_max"}) {
      const auto& v = std::string(key) == "q_lo" ? b.q_lo : std::string(key) == "q_hi" ? b.q_hi : b.qd_max;
      if (v.size() != j)
        throw InputError(loc(n[key]), std::string(key) + " has " + std::to_string(v.size()) + " values for " +
                                          std::to_string(j) + " joints");
    }
    if (static_cast<int>(j) < s_.links)
      throw InputError(b.loc, "lower_bound covers " + std::to_string(j) + " joints, the study has " +
                                  std::to_string(s_.links) + " links");
    s_.lower_bound = std::move(b);
  }

  void parse_cartesian(const YAML::Node& n) {
    require_map(n, file_, "cartesian");
    check_keys(n, file_, {"diagram", "file", "columns", "reference"}, "cartesian");
    StudyCartesian c;
    c.loc = loc(n);
    for (const char* key : {"file", "columns", "reference"})
      if (!n[key]) throw InputError(c.loc, std::string("cartesian needs '") + key + "'");
    if (n["diagram"]) c.diagram = diagram_per_controller(n["diagram"]);
    c.file = str(n["file"], "file");
    c.columns = strings(n["columns"], "columns");
    c.references = strings(n["reference"], "reference");
    if (c.columns.empty()) throw InputError(loc(n["columns"]), "cartesian columns must not be empty");
    if (c.references.size() != c.columns.size())
      throw InputError(loc(n["reference"]), "cartesian reference needs one column per column (" +
                                                std::to_string(c.columns.size()) + ")");
    s_.cartesian = std::move(c);
  }

  void parse_tracking(const YAML::Node& n) {
    require_map(n, file_, "tracking");
    check_keys(n, file_, {"diagram", "figure"}, "tracking");
    StudyTracking t;
    t.loc = loc(n);
    if (!n["diagram"]) throw InputError(t.loc, "tracking needs 'diagram'");
    if (!s_.has_error_signal) throw InputError(t.loc, "tracking needs signals.error");
    t.diagram = diagram_per_controller(n["diagram"]);
    t.figure = {true, "tracking_error.png", "Tracking a smooth reference: errors", "", "", "", {}, {}, false};
    if (n["figure"]) figure(n["figure"], "the tracking figure", t.figure, true);
    s_.tracking = std::move(t);
  }

  void parse_margins(const YAML::Node& n) {
    require_map(n, file_, "margins");
    check_keys(n, file_, {"loop", "set", "poses", "controllers", "figure"}, "margins");
    StudyMargins m;
    m.loc = loc(n);
    for (const char* key : {"loop", "poses", "controllers"})
      if (!n[key]) throw InputError(m.loc, std::string("margins needs '") + key + "'");
    m.loop = str(n["loop"], "loop");
    if (n["set"]) m.set = strings(n["set"], "set");
    const YAML::Node poses = n["poses"];
    if (!poses.IsSequence() || poses.size() == 0)
      throw InputError(loc(poses), "margins poses must be a list of {name, at, set}");
    for (const auto& p : poses) {
      require_map(p, file_, "a pose");
      check_keys(p, file_, {"name", "at", "set"}, "a pose");
      StudyPose pose;
      if (!p["name"] || !p["at"]) throw InputError(loc(p), "a pose needs 'name' and 'at'");
      pose.name = str(p["name"], "name");
      pose.at = number(p["at"], "at");
      if (!(pose.at >= 0)) throw InputError(loc(p["at"]), "a pose's 'at' must be >= 0");
      if (p["set"]) pose.set = strings(p["set"], "set");
      m.poses.push_back(std::move(pose));
    }
    m.controllers = strings(n["controllers"], "controllers");
    for (std::size_t k = 0; k < m.controllers.size(); ++k) {
      const bool known = std::any_of(s_.controllers.begin(), s_.controllers.end(),
                                     [&](const StudyEntry& e) { return e.name == m.controllers[k]; });
      if (!known) throw InputError(loc(n["controllers"][k]), "margins: no controller named '" + m.controllers[k] + "'");
    }
    m.figure = {true, "margins_bode.png", "Loop transfer of each joint, opened at the drive torque", "", "", "", {}, {}, false};
    if (n["figure"]) figure(n["figure"], "the margins figure", m.figure, false);
    s_.margins = std::move(m);
  }

  // A diagram path that may hold {id}: resolved against the study file, and each controller's file found.
  std::string diagram_per_controller(const YAML::Node& n) {
    const std::string given = str(n, "diagram");
    if (given.find("{id}") == std::string::npos) return path(n, "diagram");
    const fs::path p(given);
    const std::string resolved =
        (p.is_absolute() ? p : fs::path(file_).parent_path() / p).lexically_normal().string();
    for (const auto& e : s_.controllers) {
      std::error_code ec;
      if (!fs::is_regular_file(expand(resolved, 0, e.id), ec))
        throw InputError(loc(n), "diagram file '" + expand(given, 0, e.id) + "' of " + e.name +
                                     " not found (looked for " + expand(resolved, 0, e.id) + ")");
    }
    return resolved;
  }

  void parse_robustness(const YAML::Node& n) {
    require_map(n, file_, "robustness");
    check_keys(n, file_, {"terms", "labels"}, "robustness");
    s_.robustness.loc = loc(n);
    if (n["terms"]) s_.robustness.terms = strings(n["terms"], "terms");
    if (const YAML::Node l = n["labels"]) {
      require_map(l, file_, "labels");
      for (const auto& kv : l) s_.robustness.labels[kv.first.Scalar()] = str(kv.second, "a label");
    }
  }

  // One picture per quantity, one panel per link (a file name with {i} draws one picture per link instead).
  void set_figure_defaults() {
    s_.step = {true, "fig5_step.png", "Figure 5: step responses", "", "", "", {}, {}, false};
    s_.torque_fig = {true, "fig6_torque.png", "Figure 6: joint torques", "", "", "", {}, {}, false};
    s_.error_fig = {true, "fig7_error.png", "Figure 7: tracking errors", "", "", "", {}, {}, true};
    s_.convergence = {true,
                      "fig8_convergence.png",
                      "Figure 8: PSO convergence (solid: best, dashed: mean)",
                      "objective",
                      "",
                      "",
                      {},
                      {},
                      true};
  }

  std::string range(const YAML::Node& n, const std::string& what) {
    if (!n.IsSequence() || n.size() != 2) throw InputError(loc(n), what + " must be [min, max]");
    const double lo = number(n[0], what), hi = number(n[1], what);
    if (!(lo < hi)) throw InputError(loc(n), what + " needs min < max");
    return format_number(lo) + ":" + format_number(hi);
  }

  void figure(const YAML::Node& n, const std::string& what, StudyFigure& f, bool has_ranges) {
    f.loc = loc(n);
    if (n.IsScalar() && (n.Scalar() == "false" || n.Scalar() == "off")) {
      f.enabled = false;
      return;
    }
    if (n.IsNull()) return;
    require_map(n, file_, what);
    if (has_ranges)
      check_keys(n, file_, {"file", "title", "ylabel", "xrange", "yrange", "logy", "controllers"}, what);
    else
      check_keys(n, file_, {"file", "title", "ylabel", "logy", "controllers"}, what);
    if (n["file"]) f.file = str(n["file"], "file");
    if (n["title"]) f.title = str(n["title"], "title");
    if (n["ylabel"]) f.ylabel = str(n["ylabel"], "ylabel");
    if (n["xrange"]) f.xrange = range(n["xrange"], "xrange");
    if (n["yrange"]) f.yrange = range(n["yrange"], "yrange");
    if (n["logy"]) f.log_y = boolean(n["logy"], "logy");
    if (const YAML::Node c = n["controllers"]) {
      f.controllers = strings(c, "controllers");
      std::vector<std::string> names;
      for (const auto& e : s_.controllers) names.push_back(e.name);
      for (std::size_t k = 0; k < f.controllers.size(); ++k) {
        if (std::find(names.begin(), names.end(), f.controllers[k]) != names.end()) continue;
        InputError err(loc(c[k]), "no controller is named '" + f.controllers[k] + "'");
        const std::string guess = closest_match(f.controllers[k], names);
        if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
        throw err;
      }
    }
    const std::string ext = fs::path(f.file).extension().string();
    if (ext != ".png" && ext != ".svg")
      throw InputError(n["file"] ? loc(n["file"]) : f.loc, what + " file must end in .png or .svg");
  }

  void parse_figures(const YAML::Node& n) {
    require_map(n, file_, "figures");
    check_keys(n, file_, {"step", "torque", "error", "convergence", "diagrams"}, "figures");
    if (n["step"]) figure(n["step"], "the step figure", s_.step, true);
    if (n["torque"]) figure(n["torque"], "the torque figure", s_.torque_fig, true);
    if (n["error"]) figure(n["error"], "the error figure", s_.error_fig, true);
    if (s_.error_fig.enabled && !s_.has_error_signal && n["error"])
      throw InputError(loc(n["error"]), "the error figure needs signals.error");
    if (n["convergence"]) figure(n["convergence"], "the convergence figure", s_.convergence, false);
    if (const YAML::Node d = n["diagrams"]) {
      if (!d.IsSequence()) throw InputError(loc(d), "diagrams must be a list of {diagram, file, caption}");
      for (const auto& item : d) {
        require_map(item, file_, "a diagram figure");
        check_keys(item, file_, {"diagram", "file", "caption"}, "a diagram figure");
        StudyDiagramFigure f;
        f.loc = loc(item);
        for (const char* key : {"diagram", "file"})
          if (!item[key]) throw InputError(f.loc, std::string("a diagram figure needs '") + key + "'");
        f.diagram = path(item["diagram"], "diagram");
        f.file = str(item["file"], "file");
        const std::string ext = fs::path(f.file).extension().string();
        if (ext != ".svg" && ext != ".png" && ext != ".dot")
          throw InputError(loc(item["file"]), "a diagram figure must end in .svg, .png or .dot");
        if (item["caption"]) f.caption = str(item["caption"], "caption");
        s_.diagrams.push_back(std::move(f));
      }
    }
  }

  std::string file_;
  StudySpec s_;
  std::set<std::string> ids_, names_;
};

}  // namespace

StudySpec load_study(const std::string& path) {
  StudySpec s = Parser(path).parse();
  if (!s.has_error_signal) s.error_fig.enabled = false;
  return s;
}

}  // namespace blocksim::tuning
