#include "scheduler/diagram_spec.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include "scheduler/solver.hpp"
#include "util/number_format.hpp"
#include "util/yaml_util.hpp"

namespace blocksim {

namespace {

PortRef parse_port_ref(const std::string& text, const SourceLoc& loc) {
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const std::string t = trim(text);
  if (t.empty()) throw InputError(loc, "empty block name in connection");
  const auto dot = t.rfind('.');
  PortRef r;
  if (dot == std::string::npos) {
    r.block = t;
  } else {
    r.block = t.substr(0, dot);
    r.port = t.substr(dot + 1);
    if (r.block.empty() || r.port.empty()) throw InputError(loc, "'" + t + "' is not of the form block.port");
  }
  return r;
}

void require_jacobian(const std::string& v, const SourceLoc& loc) {
  static const std::vector<std::string> kinds = {"auto", "dq"};
  if (v == kinds[0] || v == kinds[1]) return;
  InputError err(loc,
                 "solver jacobian must be auto (the blocks' partials where they all give them) or dq "
                 "(difference quotients), not '" +
                     v + "'");
  const std::string guess = closest_match(v, kinds);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  throw err;
}

void parse_solver(const YAML::Node& node, const std::string& file, SolverSpec& s) {
  require_map(node, file, "solver");
  check_keys(node, file,
             {"method", "t_end", "dt", "log_dt", "rtol", "atol", "max_step", "initial_step", "max_order",
              "jacobian", "event_tol", "zeno_events", "zeno_span", "max_magnitude"},
             "solver");
  s.loc = loc_of(node, file);
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    s.locs[key] = loc_of(kv.second, file);
    if (key == "method") {
      s.method = yaml_string(kv.second, file, "solver method");
      require_solver(s.method, loc_of(kv.second, file));
      continue;
    }
    if (key == "jacobian") {
      s.jacobian = yaml_string(kv.second, file, "solver jacobian");
      require_jacobian(s.jacobian, loc_of(kv.second, file));
      continue;
    }
    const double v = yaml_number(kv.second, file, "solver " + key);
    if (key == "t_end") s.t_end = v;
    if (key == "dt") s.dt = v;
    if (key == "log_dt") s.log_dt = v;
    if (key == "rtol") s.rtol = v;
    if (key == "atol") s.atol = v;
    if (key == "max_step") s.max_step = v;
    if (key == "initial_step") s.initial_step = v;
    if (key == "event_tol") s.event_tol = v;
    if (key == "zeno_span") s.zeno_span = v;
    if (key == "max_magnitude") s.max_magnitude = v;
    if (key == "max_order" || key == "zeno_events") {
      if (v != std::floor(v) || !(std::abs(v) < 1e9))
        throw InputError(loc_of(kv.second, file), "solver " + key + " must be a whole number");
      (key == "max_order" ? s.max_order : s.zeno_events) = static_cast<int>(v);
    }
  }
}

// A block's own absolute tolerance for its continuous states (variable-step solvers): a number, or a list
// with one per state. The errors name the block: a bare "atol" reads as the solver's.
std::vector<double> parse_block_atol(const YAML::Node& node, const std::string& file,
                                     const std::string& block) {
  std::vector<double> atol;
  if (node.IsSequence()) {
    for (const auto& v : node) atol.push_back(yaml_number(v, file, "atol"));
  } else {
    atol.push_back(yaml_number(node, file, "atol"));
  }
  const std::string prefix = "block '" + block + "': ";
  if (atol.empty())
    throw InputError(loc_of(node, file), prefix + "atol is a number, or a list with one per state");
  for (double v : atol) {
    if (!(v > 0)) throw InputError(loc_of(node, file), prefix + "atol must be > 0, got " + format_number(v));
  }
  return atol;
}

SourceLoc field_loc(const SolverSpec& s, const std::string& key) {
  auto it = s.locs.find(key);
  return it == s.locs.end() ? s.loc : it->second;
}

}  // namespace

std::vector<std::string> solver_warnings(const SolverSpec& s) {
  std::vector<std::string> out;
  const SolverInfo* info = find_solver(s.method);
  if (info == nullptr) return out;
  const auto ignored = [&](const std::string& key, const std::string& applies_to) {
    if (s.locs.count(key) == 0) return;
    out.push_back(to_string(field_loc(s, key)) + ": warning: solver " + s.method + " ignores " + key +
                  " (it applies to " + applies_to + ")");
  };
  if (info->fixed_step) {
    for (const char* key : {"rtol", "atol", "max_step", "initial_step", "event_tol"})
      ignored(key, "the variable-step solvers dopri5, bdf and adams; " + s.method + " takes steps of dt");
  }
  if (s.method != "bdf" && s.method != "adams")
    ignored("jacobian", "bdf and adams, which solve a Newton iteration");
  return out;
}

void validate_solver(const SolverSpec& s) {
  require_solver(s.method, field_loc(s, "method"));
  const bool fixed = find_solver(s.method)->fixed_step;
  if (!(s.dt > 0)) throw InputError(field_loc(s, "dt"), "solver dt must be > 0, got " + format_number(s.dt));
  if (!(s.max_magnitude > 0))
    throw InputError(field_loc(s, "max_magnitude"),
                     "solver max_magnitude must be > 0, got " + format_number(s.max_magnitude));
  if (!(s.t_end >= 0))
    throw InputError(field_loc(s, "t_end"), "solver t_end must be >= 0, got " + format_number(s.t_end));
  if (s.log_dt < 0) throw InputError(field_loc(s, "log_dt"), "solver log_dt must be > 0");
  const double log_dt = s.log_dt > 0 ? s.log_dt : s.dt;
  if (fixed && s.t_end / s.dt > 1e9) {
    const double steps = std::ceil(s.t_end / s.dt);
    throw InputError(field_loc(s, "dt"),
                     "t_end/dt asks for " +
                         (std::isfinite(steps) ? format_number(steps) : "more than 10^308") +
                         " steps; the limit is 10^9",
                     {"use a larger dt, or a variable-step solver (dopri5, bdf)"});
  }
  if (s.t_end / log_dt > 1e8) {
    const double rows = std::ceil(s.t_end / log_dt);
    throw InputError(field_loc(s, s.log_dt > 0 ? "log_dt" : "dt"),
                     "t_end/log_dt asks for " +
                         (std::isfinite(rows) ? format_number(rows) : "more than 10^308") +
                         " logged rows; the limit is 10^8",
                     {"set a larger solver log_dt"});
  }
  if (fixed) {
    const double ratio = log_dt / s.dt;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1) {
      throw InputError(field_loc(s, "log_dt"),
                       "log_dt (" + format_number(log_dt) + ") must be a whole multiple of dt (" +
                           format_number(s.dt) + ") for the fixed-step solver " + s.method);
    }
    return;
  }
  require_jacobian(s.jacobian, field_loc(s, "jacobian"));
  if (!(s.rtol > 0) || !(s.atol > 0))
    throw InputError(field_loc(s, s.rtol > 0 ? "atol" : "rtol"),
                     s.method + " needs rtol > 0 and atol > 0, got rtol=" + format_number(s.rtol) +
                         ", atol=" + format_number(s.atol));
  if (s.max_step < 0) throw InputError(field_loc(s, "max_step"), "max_step must be >= 0");
  if (s.initial_step < 0) throw InputError(field_loc(s, "initial_step"), "initial_step must be >= 0");
  if (!(s.event_tol > 0) || s.event_tol > 1e-3)
    throw InputError(field_loc(s, "event_tol"),
                     "event_tol must be in (0, 1e-3], got " + format_number(s.event_tol));
  if (!(s.zeno_span > 0))
    throw InputError(field_loc(s, "zeno_span"), "zeno_span must be > 0, got " + format_number(s.zeno_span));
  if (s.zeno_events < 1)
    throw InputError(field_loc(s, "zeno_events"),
                     "zeno_events must be >= 1, got " + std::to_string(s.zeno_events));
  const int top = s.method == "adams" ? 12 : s.method == "bdf" ? 5 : 0;
  if (s.max_order != 0 && (top == 0 || s.max_order < 1 || s.max_order > top)) {
    throw InputError(field_loc(s, "max_order"),
                     top == 0 ? "max_order applies to bdf (1-5) and adams (1-12), not " + s.method
                              : s.method + " max_order must be in 1.." + std::to_string(top) + ", got " +
                                    std::to_string(s.max_order));
  }
}

SampleTimeSpec evaluate_sample_time(const SampleTimeSpec& given, const ScopeValues& scope) {
  SampleTimeSpec s = given;
  const auto one_number = [&](const ParamExpr& e, const char* what) {
    const Value v = evaluate_numbers(e, scope);
    if (!v.is_scalar()) throw InputError(e.loc, std::string("sample_time ") + what + " must be one number");
    return v.numbers(0, 0);
  };
  s.period = one_number(s.period_expr, "period");
  s.offset = one_number(s.offset_expr, "offset");
  // An expression's value is part of the message: the file shows only its text.
  const auto value_note = [](const ParamExpr& e, double v) {
    return e.kind == ParamExpr::Kind::Number ? std::string() : " (it is " + format_number(v) + ")";
  };
  if (!(s.period > 0))
    throw InputError(s.loc, "sample_time period must be > 0" + value_note(s.period_expr, s.period));
  if (!(s.offset >= 0 && s.offset < s.period))
    throw InputError(s.loc,
                     "sample_time offset must be in [0, period)" + value_note(s.offset_expr, s.offset));
  return s;
}

DiagramSpec load_diagram_spec(const std::string& path) {
  DiagramSpec d;
  d.file = path;
  d.dir = std::filesystem::path(path).parent_path().string();
  const std::string& file = d.file;
  YAML::Node root = load_yaml_file(path);
  require_map(root, file, "a diagram");
  check_keys(root, file,
             {"name", "solver", "algebraic_loops", "parameters", "blocks", "connections", "description"},
             "a diagram");
  d.name =
      root["name"] ? yaml_string(root["name"], file, "name") : std::filesystem::path(path).stem().string();
  if (root["solver"]) parse_solver(root["solver"], file, d.solver);
  if (const YAML::Node loops = root["algebraic_loops"]) {
    const std::string v = yaml_string(loops, file, "algebraic_loops");
    if (v != "error" && v != "solve") {
      throw InputError(loc_of(loops, file), "algebraic_loops must be 'error' or 'solve', not '" + v + "'",
                       {"the choices are: error (a loop of direct-feedthrough blocks is an error, the "
                        "default); solve (each such loop is solved by Newton's method)"});
    }
    d.solve_loops = v == "solve";
  }
  if (const YAML::Node params = root["parameters"]) {
    require_map(params, file, "parameters");
    for (const auto& kv : params) {
      const std::string name = kv.first.Scalar();
      d.parameters.emplace_back(name, parse_param_expr(kv.second, file));
      d.parameter_locs[name] = loc_of(kv.first, file);
    }
  }
  const YAML::Node blocks = root["blocks"];
  if (!blocks) throw InputError({file, 1, 1}, "a diagram needs a 'blocks' list");
  if (!blocks.IsSequence()) throw InputError(loc_of(blocks, file), "'blocks' must be a list");
  std::map<std::string, SourceLoc> seen;
  for (const auto& b : blocks) {
    require_map(b, file, "a block");
    check_keys(b, file, {"name", "type", "params", "sample_time", "atol", "description"}, "a block");
    BlockSpec spec;
    spec.loc = loc_of(b, file);
    if (!b["name"]) throw InputError(spec.loc, "block has no 'name'");
    if (!b["type"]) throw InputError(spec.loc, "block has no 'type'");
    spec.name = yaml_string(b["name"], file, "block name");
    spec.type = yaml_string(b["type"], file, "block type");
    spec.type_loc = loc_of(b["type"], file);
    if (spec.name.empty() || spec.name.find_first_of("./ \t->") != std::string::npos) {
      throw InputError(
          loc_of(b["name"], file),
          "block name '" + spec.name + "' may not be empty or contain '.', '/', '-', '>' or spaces");
    }
    if (auto [it, fresh] = seen.emplace(spec.name, spec.loc); !fresh) {
      throw InputError(loc_of(b["name"], file), "duplicate block name '" + spec.name + "'",
                       {"first defined at " + to_string(it->second)});
    }
    if (const YAML::Node p = b["params"]) {
      if (!p.IsNull()) {
        require_map(p, file, "block params");
        for (const auto& kv : p) {
          const std::string key = kv.first.Scalar();
          if (spec.type == "subsystem" && key == "parameters") {
            if (kv.second.IsNull()) continue;
            require_map(kv.second, file, "subsystem parameters");
            for (const auto& sp : kv.second) {
              spec.subsystem_parameters[sp.first.Scalar()] = {parse_param_expr(sp.second, file),
                                                              loc_of(sp.first, file)};
            }
            continue;
          }
          spec.params[key] = {parse_param_expr(kv.second, file), loc_of(kv.first, file)};
        }
      }
    }
    if (const YAML::Node st = b["sample_time"]) {
      SampleTimeSpec s;
      s.loc = loc_of(st, file);
      if (st.IsSequence()) {
        if (st.size() != 2) throw InputError(s.loc, "sample_time is a period, or [period, offset]");
        s.period_expr = parse_param_expr(st[0], file);
        s.offset_expr = parse_param_expr(st[1], file);
      } else {
        s.period_expr = parse_param_expr(st, file);
        s.offset_expr.loc = s.loc;  // 0
      }
      // Numbers are checked here, where the file is read; expressions when they are evaluated.
      const bool numbers =
          s.period_expr.kind == ParamExpr::Kind::Number && s.offset_expr.kind == ParamExpr::Kind::Number;
      if (numbers) s = evaluate_sample_time(s, {});
      spec.sample_time = s;
    }
    if (const YAML::Node atol = b["atol"]) {
      spec.atol = parse_block_atol(atol, file, spec.name);
      spec.atol_loc = loc_of(atol, file);
    }
    d.blocks.push_back(std::move(spec));
  }
  if (const YAML::Node conns = root["connections"]) {
    if (!conns.IsSequence())
      throw InputError(loc_of(conns, file), "'connections' must be a list of \"a -> b.u\"");
    for (const auto& c : conns) {
      const SourceLoc loc = loc_of(c, file);
      const std::string text = yaml_string(c, file, "connection");
      const auto arrow = text.find("->");
      if (arrow == std::string::npos)
        throw InputError(loc, "connection '" + text + "' must be \"source -> destination\"");
      ConnectionSpec cs;
      cs.loc = loc;
      cs.from = parse_port_ref(text.substr(0, arrow), loc);
      cs.to = parse_port_ref(text.substr(arrow + 2), loc);
      d.connections.push_back(std::move(cs));
    }
  }
  return d;
}

}  // namespace blocksim
