#include "tuning/spec.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include "util/number_format.hpp"
#include "scheduler/solver.hpp"
#include "util/yaml_util.hpp"

namespace blocksim::tuning {

namespace {

namespace fs = std::filesystem;

struct MetricName {
  Metric metric;
  const char* name;
};
constexpr MetricName kMetrics[] = {
    {Metric::mse, "mse"},
    {Metric::iae, "iae"},
    {Metric::ise, "ise"},
    {Metric::itae, "itae"},
    {Metric::overshoot, "overshoot"},
    {Metric::rise_time, "rise_time"},
    {Metric::settling_time, "settling_time"},
    {Metric::steady_state_error, "steady_state_error"},
    {Metric::final_error, "final_error"},
    {Metric::peak, "peak"},
    {Metric::chattering, "chattering"},
    {Metric::total_variation, "total_variation"},
    {Metric::reversals, "reversals"},
    {Metric::rms, "rms"},
};

// Parameter values as canonical text, for the checkpoint identity.
std::string expr_text(const ParamExpr& e) {
  switch (e.kind) {
    case ParamExpr::Kind::Number:
      return format_number(e.number);
    case ParamExpr::Kind::Text:
      return "\"" + e.text + "\"";
    case ParamExpr::Kind::List: {
      std::string s = "[";
      for (std::size_t i = 0; i < e.items.size(); ++i) s += (i ? "," : "") + expr_text(e.items[i]);
      return s + "]";
    }
  }
  return "";
}

std::vector<std::string> string_list(const YAML::Node& node, const std::string& file, const std::string& what,
                                     std::vector<SourceLoc>* locs) {
  std::vector<std::string> out;
  if (node.IsScalar()) {
    out.push_back(node.Scalar());
    if (locs) locs->push_back(loc_of(node, file));
    return out;
  }
  if (!node.IsSequence() || node.size() == 0)
    throw InputError(loc_of(node, file), what + " must be a non-empty list of names");
  for (const auto& item : node) {
    out.push_back(yaml_string(item, file, what + " entry"));
    if (locs) locs->push_back(loc_of(item, file));
  }
  return out;
}

class Parser {
 public:
  explicit Parser(const std::string& path) : file_(path) {}

  Spec parse() {
    spec_.file = file_;
    const YAML::Node root = load_yaml_file(file_, "a tune spec");
    require_map(root, file_, "a tune spec");
    check_keys(root, file_, {"diagram", "tunables", "objective", "pso", "run", "sweep", "description"},
               "a tune spec");
    const SourceLoc top{file_, 1, 1};
    if (!root["diagram"]) throw InputError(top, "the tune spec has no 'diagram' (the diagram file to tune)");
    parse_diagram(root["diagram"]);
    if (root["tunables"]) parse_tunables(root["tunables"]);
    if (!root["objective"]) throw InputError(top, "the tune spec has no 'objective'");
    parse_objective(root["objective"]);
    spec_.pso_loc = top;
    if (root["pso"]) parse_pso(root["pso"]);
    if (root["run"]) parse_run(root["run"]);
    if (root["sweep"]) parse_sweep(root["sweep"]);
    build_canonical();
    return std::move(spec_);
  }

 private:
  SourceLoc loc(const YAML::Node& n) const { return loc_of(n, file_); }
  double number(const YAML::Node& n, const std::string& what) const { return yaml_number(n, file_, what); }

  void parse_diagram(const YAML::Node& n) {
    const std::string given = yaml_string(n, file_, "diagram");
    spec_.diagram_given = given;
    spec_.diagram_loc = loc(n);
    const fs::path p(given);
    const fs::path resolved = p.is_absolute() ? p : fs::path(file_).parent_path() / p;
    spec_.diagram = resolved.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec))
      throw InputError(spec_.diagram_loc,
                       "diagram file '" + given + "' not found (looked for " + spec_.diagram + ")");
  }

  void parse_tunables(const YAML::Node& n) {
    spec_.tunables_loc = loc(n);
    if (!n.IsSequence() || n.size() == 0)
      throw InputError(loc(n), "tunables must be a list of {name, lower, upper, scale}");
    std::set<std::string> seen;
    for (const auto& t : n) {
      require_map(t, file_, "a tunable");
      check_keys(t, file_, {"name", "lower", "upper", "scale"}, "a tunable");
      Tunable tu;
      if (!t["name"])
        throw InputError(loc(t), "a tunable needs a 'name' (parameter, block.param or block.param[i])");
      tu.name = yaml_string(t["name"], file_, "tunable name");
      tu.loc = loc(t["name"]);
      parse_target(tu.name, tu.loc);
      if (!seen.insert(tu.name).second) throw InputError(tu.loc, "tunable '" + tu.name + "' is listed twice");
      for (const char* key : {"lower", "upper"})
        if (!t[key]) throw InputError(loc(t), "tunable '" + tu.name + "' needs '" + key + "'");
      tu.lower = number(t["lower"], "lower");
      tu.upper = number(t["upper"], "upper");
      if (!(tu.lower < tu.upper))
        throw InputError(loc(t["upper"]), "tunable '" + tu.name + "': upper (" + format_number(tu.upper) +
                                              ") must be greater than lower (" + format_number(tu.lower) +
                                              ")");
      if (t["scale"]) {
        const std::string scale = yaml_string(t["scale"], file_, "scale");
        if (scale == "log") {
          tu.log_scale = true;
        } else if (scale != "linear") {
          InputError err(loc(t["scale"]), "unknown scale '" + scale + "' (linear or log)");
          const std::string guess = closest_match(scale, {"linear", "log"});
          if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
          throw err;
        }
        if (tu.log_scale && !(tu.lower > 0))
          throw InputError(loc(t["lower"]), "tunable '" + tu.name + "' has scale log, so lower must be > 0");
      }
      spec_.tunables.push_back(std::move(tu));
    }
  }

  void parse_objective(const YAML::Node& n) {
    require_map(n, file_, "objective");
    check_keys(n, file_, {"terms", "scenarios", "penalty"}, "objective");
    if (!n["terms"]) throw InputError(loc(n), "the objective has no 'terms'");
    const YAML::Node terms = n["terms"];
    if (!terms.IsSequence() || terms.size() == 0)
      throw InputError(loc(terms),
                       "objective terms must be a non-empty list of {metric, scope, columns, ...}");
    for (const auto& t : terms) parse_term(t);
    // Unique names, so that sweep.csv has one column per term.
    std::set<std::string> names;
    for (auto& t : spec_.terms) {
      if (names.insert(t.name).second) continue;
      for (int k = 2;; ++k) {
        const std::string n2 = t.name + "_" + std::to_string(k);
        if (names.insert(n2).second) {
          t.name = n2;
          break;
        }
      }
    }
    if (n["penalty"]) {
      spec_.penalty = number(n["penalty"], "penalty");
      if (!(spec_.penalty > 0)) throw InputError(loc(n["penalty"]), "penalty must be > 0");
    }
    if (n["scenarios"]) {
      const YAML::Node sc = n["scenarios"];
      if (!sc.IsSequence() || sc.size() == 0)
        throw InputError(loc(sc), "scenarios must be a non-empty list of {set: {name: value}}");
      for (const auto& s : sc) {
        Scenario scen;
        scen.loc = loc(s);
        if (!s.IsMap() && !(s.IsNull()))
          throw InputError(loc(s), "a scenario must be a map: {} or {set: {name: value}}");
        if (s.IsMap()) {
          check_keys(s, file_, {"set"}, "a scenario");
          if (const YAML::Node set = s["set"]) {
            require_map(set, file_, "a scenario's set");
            for (const auto& kv : set) {
              const std::string target = kv.first.Scalar();
              const SourceLoc l = loc(kv.first);
              parse_target(target, l);
              for (const auto& tu : spec_.tunables)
                if (tu.name == target)
                  throw InputError(l, "scenario sets '" + target +
                                          "', which is tuned; a scenario may only set other parameters");
              scen.set.set(target, parse_param_expr(kv.second, file_), l);
            }
          }
        }
        spec_.scenarios.push_back(std::move(scen));
      }
    } else {
      spec_.scenarios.push_back(Scenario{{}, loc(n)});
    }
  }

  void parse_term(const YAML::Node& t) {
    require_map(t, file_, "an objective term");
    check_keys(t, file_,
               {"metric", "scope", "columns", "ref", "weight", "name", "band", "cutoff_hz", "threshold"},
               "an objective term");
    Term term;
    term.loc = loc(t);
    if (!t["metric"]) throw InputError(term.loc, "an objective term needs a 'metric'");
    const std::string m = yaml_string(t["metric"], file_, "metric");
    const auto metric = parse_metric(m);
    if (!metric) {
      InputError err(loc(t["metric"]), "unknown metric '" + m + "'");
      const std::string guess = closest_match(m, metric_names());
      if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
      std::string all;
      for (const auto& name : metric_names()) all += (all.empty() ? "" : ", ") + name;
      err.add_note("the metrics are: " + all);
      throw err;
    }
    term.metric = *metric;
    if (!t["scope"]) throw InputError(term.loc, "an objective term needs a 'scope' (a scope block's name)");
    term.scope = yaml_string(t["scope"], file_, "scope");
    term.scope_loc = loc(t["scope"]);
    if (!t["columns"]) throw InputError(term.loc, "an objective term needs 'columns' (labels of the scope)");
    term.columns = string_list(t["columns"], file_, "columns", &term.column_locs);
    if (needs_reference(term.metric)) {
      if (!t["ref"])
        throw InputError(term.loc,
                         std::string("metric '") + m + "' needs 'ref': a column or a number per column");
      const YAML::Node ref = t["ref"];
      std::vector<YAML::Node> items;
      if (ref.IsSequence()) {
        for (const auto& r : ref) items.push_back(r);
      } else {
        items.push_back(ref);
      }
      if (items.size() != 1 && items.size() != term.columns.size())
        throw InputError(loc(ref), "ref has " + std::to_string(items.size()) + " entries for " +
                                       std::to_string(term.columns.size()) +
                                       " columns (give one per column, or one for all)");
      for (const auto& r : items) {
        Reference rf;
        rf.loc = loc(r);
        if (!r.IsScalar()) throw InputError(rf.loc, "a ref is a column name or a number");
        double v = 0;
        if (r.Tag() != "!" && YAML::convert<double>::decode(r, v)) {
          if (!std::isfinite(v)) throw InputError(rf.loc, "a ref number must be finite");
          rf.value = v;
        } else {
          rf.is_column = true;
          rf.column = r.Scalar();
        }
        term.refs.push_back(rf);
      }
      while (term.refs.size() < term.columns.size()) term.refs.push_back(term.refs.front());
    } else if (t["ref"]) {
      throw InputError(loc(t["ref"]),
                       std::string("metric '") + m + "' measures a signal on its own and takes no 'ref'");
    }
    if (t["weight"]) {
      term.weight = number(t["weight"], "weight");
      if (term.weight < 0) throw InputError(loc(t["weight"]), "weight must be >= 0");
    }
    if (t["band"]) {
      if (term.metric != Metric::settling_time)
        throw InputError(loc(t["band"]), "'band' applies to metric settling_time only");
      term.band = number(t["band"], "band");
      if (!(term.band > 0 && term.band < 1)) throw InputError(loc(t["band"]), "band must be in (0, 1)");
    }
    if (t["cutoff_hz"]) {
      if (term.metric != Metric::chattering)
        throw InputError(loc(t["cutoff_hz"]), "'cutoff_hz' applies to metric chattering only");
      term.cutoff_hz = number(t["cutoff_hz"], "cutoff_hz");
      if (!(term.cutoff_hz > 0)) throw InputError(loc(t["cutoff_hz"]), "cutoff_hz must be > 0");
    }
    if (t["threshold"]) {
      if (term.metric != Metric::reversals)
        throw InputError(loc(t["threshold"]), "'threshold' applies to metric reversals only");
      term.threshold = number(t["threshold"], "threshold");
      if (!(term.threshold > 0)) throw InputError(loc(t["threshold"]), "threshold must be > 0");
    }
    term.name = t["name"] ? yaml_string(t["name"], file_, "name") : m + "_" + term.scope;
    spec_.terms.push_back(std::move(term));
  }

  void parse_pso(const YAML::Node& n) {
    require_map(n, file_, "pso");
    spec_.pso_loc = loc(n);
    check_keys(n, file_,
               {"particles", "iterations", "w", "c1", "c2", "vmax", "variant", "topology", "bounds", "stall",
                "seed"},
               "pso");
    pso::Options& o = spec_.pso;
    if (const YAML::Node v = n["variant"]) {
      const std::string s = yaml_string(v, file_, "variant");
      const auto parsed = pso::parse_variant(s);
      if (!parsed) choice_error(v, "variant", s, {"inertia", "constriction", "random"});
      o = pso::Options::defaults(*parsed);  // constriction brings its own c1 = c2 = 2.05
    }
    if (const YAML::Node v = n["particles"]) o.particles = yaml_whole(v, file_, "particles", 1, 100000);
    if (const YAML::Node v = n["iterations"]) o.iterations = yaml_whole(v, file_, "iterations", 1, 10000000);
    if (const YAML::Node v = n["seed"]) o.seed = yaml_whole(v, file_, "seed", 0, UINT64_MAX);
    if (const YAML::Node v = n["w"]) {
      if (v.IsSequence()) {
        if (v.size() != 2) throw InputError(loc(v), "w is a number or [start, end]");
        o.w_start = number(v[0], "w start");
        o.w_end = number(v[1], "w end");
      } else {
        o.w_start = o.w_end = number(v, "w");
      }
      if (o.variant == pso::Variant::constriction)
        throw InputError(loc(v),
                         "w is not used by the constriction variant (its factor chi comes from c1 + c2)");
    }
    if (const YAML::Node v = n["c1"]) o.c1 = number(v, "c1");
    if (const YAML::Node v = n["c2"]) o.c2 = number(v, "c2");
    if (const YAML::Node v = n["vmax"]) {
      o.vmax = number(v, "vmax");
      if (!(o.vmax > 0)) throw InputError(loc(v), "vmax must be > 0 (a fraction of each tunable's range)");
    }
    if (const YAML::Node v = n["topology"]) {
      const std::string s = yaml_string(v, file_, "topology");
      const auto parsed = pso::parse_topology(s);
      if (!parsed) choice_error(v, "topology", s, {"global", "ring"});
      o.topology = *parsed;
    }
    if (const YAML::Node v = n["bounds"]) {
      const std::string s = yaml_string(v, file_, "bounds");
      const auto parsed = pso::parse_bound_handling(s);
      if (!parsed) choice_error(v, "bounds", s, {"clamp", "reflect"});
      o.bounds = *parsed;
    }
    if (const YAML::Node v = n["stall"]) {
      require_map(v, file_, "stall");
      check_keys(v, file_, {"iterations", "tolerance"}, "stall");
      if (!v["iterations"]) throw InputError(loc(v), "stall needs 'iterations'");
      o.stall_iterations = yaml_whole(v["iterations"], file_, "stall iterations", 1, 10000000);
      if (v["tolerance"]) {
        o.stall_tolerance = number(v["tolerance"], "stall tolerance");
        if (o.stall_tolerance < 0) throw InputError(loc(v["tolerance"]), "stall tolerance must be >= 0");
      }
    }
    try {
      pso::validate(o);
    } catch (const std::invalid_argument& e) {
      throw InputError(loc(n), e.what());
    }
  }

  [[noreturn]] void choice_error(const YAML::Node& v, const std::string& what, const std::string& got,
                                 const std::vector<std::string>& choices) {
    std::string listed;
    for (size_t i = 0; i < choices.size(); ++i)
      listed += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
    InputError err(loc(v), "unknown " + what + " '" + got + "' (" + listed + ")");
    const std::string guess = closest_match(got, choices);
    if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
    throw err;
  }

  void parse_run(const YAML::Node& n) {
    require_map(n, file_, "run");
    check_keys(n, file_,
               {"t_end", "method", "dt", "log_dt", "rtol", "atol", "max_step", "wall_budget_s", "early_stop"},
               "run");
    RunOverrides& r = spec_.run;
    r.loc = loc(n);
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      r.locs[key] = loc(kv.second);
      if (key == "method") {
        r.method = yaml_string(kv.second, file_, "method");
        require_solver(r.method, loc(kv.second));
        continue;
      }
      if (key == "early_stop") {
        const std::string b = kv.second.IsScalar() ? kv.second.Scalar() : "";
        if (b != "true" && b != "false") throw InputError(loc(kv.second), "early_stop must be true or false");
        r.early_stop = b == "true";
        continue;
      }
      const double v = number(kv.second, key);
      if (key == "t_end") r.t_end = v;
      if (key == "dt") r.dt = v;
      if (key == "log_dt") r.log_dt = v;
      if (key == "rtol") r.rtol = v;
      if (key == "atol") r.atol = v;
      if (key == "max_step") r.max_step = v;
      if (key == "wall_budget_s") {
        if (!(v > 0)) throw InputError(loc(kv.second), "wall_budget_s must be > 0");
        r.wall_budget_s = v;
      }
    }
  }

  void parse_sweep(const YAML::Node& n) {
    require_map(n, file_, "sweep");
    check_keys(n, file_, {"grid", "samples", "seed", "ranges"}, "sweep");
    Sweep& s = spec_.sweep;
    s.loc = loc(n);
    const bool grid = bool(n["grid"]), mc = n["samples"] || n["ranges"];
    if (grid && mc)
      throw InputError(loc(n),
                       "a sweep is either a grid or a Monte-Carlo sample (samples, seed, ranges), not both");
    if (grid) {
      s.kind = Sweep::Kind::grid;
      const YAML::Node g = n["grid"];
      require_map(g, file_, "sweep grid");
      if (g.size() == 0) throw InputError(loc(g), "the sweep grid names no parameter");
      if (n["seed"])
        throw InputError(loc(n["seed"]), "seed applies to a Monte-Carlo sweep (samples, ranges) only");
      for (const auto& kv : g) {
        SweepAxis a;
        a.name = kv.first.Scalar();
        a.loc = loc(kv.first);
        parse_target(a.name, a.loc);
        if (!kv.second.IsSequence() || kv.second.size() == 0)
          throw InputError(loc(kv.second),
                           "grid values of '" + a.name + "' must be a non-empty list of numbers");
        for (const auto& v : kv.second) a.values.push_back(number(v, "a grid value"));
        s.axes.push_back(std::move(a));
      }
      return;
    }
    if (!mc) throw InputError(loc(n), "a sweep needs 'grid' or 'samples' with 'ranges'");
    s.kind = Sweep::Kind::samples;
    if (!n["samples"]) throw InputError(loc(n), "a Monte-Carlo sweep needs 'samples' (how many runs)");
    if (!n["ranges"]) throw InputError(loc(n), "a Monte-Carlo sweep needs 'ranges' ({name: [lo, hi]})");
    s.samples = yaml_whole(n["samples"], file_, "samples", 1, 100000000);
    if (n["seed"]) s.seed = yaml_whole(n["seed"], file_, "seed", 0, UINT64_MAX);
    const YAML::Node r = n["ranges"];
    require_map(r, file_, "sweep ranges");
    if (r.size() == 0) throw InputError(loc(r), "the sweep ranges name no parameter");
    for (const auto& kv : r) {
      SweepAxis a;
      a.name = kv.first.Scalar();
      a.loc = loc(kv.first);
      parse_target(a.name, a.loc);
      if (!kv.second.IsSequence() || kv.second.size() != 2)
        throw InputError(loc(kv.second), "the range of '" + a.name + "' must be [lo, hi]");
      const double lo = number(kv.second[0], "lo"), hi = number(kv.second[1], "hi");
      if (!(lo <= hi)) throw InputError(loc(kv.second), "the range of '" + a.name + "' needs lo <= hi");
      a.values = {lo, hi};
      s.axes.push_back(std::move(a));
    }
  }

  void build_canonical() {
    // The diagram as written, not as resolved: resuming from another working directory is the same tuning.
    std::string c = "diagram=" + spec_.diagram_given + ";terms=";
    for (const auto& t : spec_.terms) {
      c += std::string(to_string(t.metric)) + "(" + t.scope + ":";
      for (std::size_t i = 0; i < t.columns.size(); ++i) {
        c += (i ? "," : "") + t.columns[i];
        if (i < t.refs.size())
          c += "~" + (t.refs[i].is_column ? t.refs[i].column : format_number(t.refs[i].value));
      }
      c += ")*" + format_number(t.weight) + "/band=" + format_number(t.band) +
           "/cutoff=" + format_number(t.cutoff_hz) +
           (t.metric == Metric::reversals ? "/threshold=" + format_number(t.threshold) : std::string()) + ";";
    }
    c += "scenarios=";
    for (const auto& s : spec_.scenarios) {
      c += "{";
      for (const auto& a : s.set.items()) c += a.target + "=" + expr_text(a.value) + ",";
      c += "}";
    }
    c += ";run=";
    const auto opt = [&](const char* k, const std::optional<double>& v) {
      if (v) c += std::string(k) + "=" + format_number(*v) + ",";
    };
    opt("t_end", spec_.run.t_end);
    opt("dt", spec_.run.dt);
    opt("log_dt", spec_.run.log_dt);
    opt("rtol", spec_.run.rtol);
    opt("atol", spec_.run.atol);
    opt("max_step", spec_.run.max_step);
    if (!spec_.run.method.empty()) c += "method=" + spec_.run.method + ",";
    if (spec_.run.wall_budget_s > 0) c += "wall_budget_s=" + format_number(spec_.run.wall_budget_s);
    spec_.canonical = c;
  }

  std::string file_;
  Spec spec_;
};

}  // namespace

const char* to_string(Metric m) {
  for (const auto& e : kMetrics)
    if (e.metric == m) return e.name;
  return "?";
}

std::optional<Metric> parse_metric(const std::string& s) {
  for (const auto& e : kMetrics)
    if (s == e.name) return e.metric;
  return std::nullopt;
}

bool needs_reference(Metric m) {
  return m != Metric::peak && m != Metric::chattering && m != Metric::total_variation &&
         m != Metric::reversals && m != Metric::rms;
}

std::vector<std::string> metric_names() {
  std::vector<std::string> out;
  for (const auto& e : kMetrics) out.emplace_back(e.name);
  return out;
}

Spec load_spec(const std::string& path) {
  return Parser(path).parse();
}

void require_tunables(const Spec& spec) {
  if (spec.tunables.empty())
    throw InputError({spec.file, 1, 1}, "the tune spec has no 'tunables' (the parameters to tune)");
}

void require_sweep(const Spec& spec) {
  if (spec.sweep.kind == Sweep::Kind::none)
    throw InputError({spec.file, 1, 1},
                     "the spec has no 'sweep' (grid: {name: [values]} or samples/seed/ranges)");
}

SolverSpec solver_for(const Spec& spec, const SolverSpec& diagram_solver) {
  SolverSpec s = diagram_solver;
  const RunOverrides& r = spec.run;
  if (r.t_end) s.t_end = *r.t_end;
  if (r.dt) s.dt = *r.dt;
  if (r.log_dt) s.log_dt = *r.log_dt;
  if (r.rtol) s.rtol = *r.rtol;
  if (r.atol) s.atol = *r.atol;
  if (r.max_step) s.max_step = *r.max_step;
  if (!r.method.empty()) s.method = r.method;
  for (const auto& [key, loc] : r.locs) s.locs[key] = loc;
  try {
    validate_solver(s);
  } catch (const InputError& e) {
    // A diagram setting that no longer fits an override (log_dt vs a new dt): the override is what changed.
    if (e.loc().file == spec.file || r.locs.empty()) throw;
    InputError err(r.loc, std::string("with the run overrides, ") + e.what(), e.notes());
    err.add_note("the diagram's setting is at " + to_string(e.loc()));
    throw err;
  }
  return s;
}

}  // namespace blocksim::tuning
