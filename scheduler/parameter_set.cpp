#include "scheduler/parameter_set.hpp"

#include <algorithm>
#include <cctype>

#include "util/yaml_util.hpp"

namespace blocksim {

ParsedTarget parse_target(const std::string& target, const SourceLoc& loc) {
  ParsedTarget t;
  std::string rest = target;
  if (!rest.empty() && rest.back() == ']') {
    const auto open = rest.rfind('[');
    if (open == std::string::npos) throw InputError(loc, "'" + target + "': unbalanced ']'");
    const std::string idx = rest.substr(open + 1, rest.size() - open - 2);
    if (idx.empty() || idx.size() > 6 || !std::all_of(idx.begin(), idx.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c));
        })) {
      throw InputError(loc, "'" + target + "': the index in [] must be a whole number (0-based)");
    }
    t.index = std::stoi(idx);
    rest = rest.substr(0, open);
  }
  const auto dot = rest.rfind('.');
  if (dot == std::string::npos) {
    t.name = rest;
  } else {
    t.block = rest.substr(0, dot);
    t.name = rest.substr(dot + 1);
  }
  if (t.name.empty() || (dot != std::string::npos && t.block.empty())) {
    throw InputError(loc, "'" + target + "' is not a parameter name, block.param or block.param[i]");
  }
  if (t.block.empty() && t.index >= 0)
    throw InputError(loc, "'" + target + "': an index applies to block parameters only");
  return t;
}

void ParameterSet::set(const std::string& target, double value) {
  ParamExpr e;
  e.kind = ParamExpr::Kind::Number;
  e.number = value;
  items_.push_back({target, std::move(e), {}});
}

void ParameterSet::set(const std::string& target, ParamExpr value, SourceLoc loc) {
  items_.push_back({target, std::move(value), std::move(loc)});
}

void ParameterSet::append(const ParameterSet& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

ParameterSet ParameterSet::from_set_args(const std::vector<std::string>& args) {
  ParameterSet out;
  for (const auto& arg : args) {
    const SourceLoc loc{"--set " + arg, 0, 0};
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(loc, "--set takes NAME=VALUE");
    const std::string target = arg.substr(0, eq);
    parse_target(target, loc);
    out.set(target, parse_param_text(arg.substr(eq + 1), loc), loc);
  }
  return out;
}

ParameterSet ParameterSet::from_file(const std::string& path) {
  const YAML::Node root = load_yaml_file(path, "a parameter file");
  require_map(root, path, "a parameter file");
  ParameterSet out;
  for (const auto& kv : root) {
    const SourceLoc loc = loc_of(kv.first, path);
    const std::string target = kv.first.Scalar();
    parse_target(target, loc);
    out.set(target, parse_param_expr(kv.second, path), loc);
  }
  return out;
}

}  // namespace blocksim
