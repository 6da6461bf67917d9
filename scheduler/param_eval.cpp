#include "scheduler/param_eval.hpp"

#include "util/yaml_util.hpp"

namespace blocksim {

Params build_params(const BlockInfo& info, const std::map<std::string, GivenParam>& given,
                    const ScopeValues& scope, const std::string& block_name, const SourceLoc& block_loc,
                    const std::string& base_dir, ResourceCache* cache) {
  std::vector<std::string> known;
  for (const auto& spec : info.params) known.push_back(spec.name);
  for (const auto& [name, g] : given) {
    bool ok = false;
    for (const auto& k : known) ok = ok || k == name;
    if (ok) continue;
    InputError err(g.key_loc,
                   "block '" + block_name + "' of type '" + info.type + "' has no parameter '" + name + "'");
    const std::string guess = closest_match(name, known);
    if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
    if (known.empty())
      err.add_note("type '" + info.type + "' takes no parameters");
    else {
      std::string all;
      for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
      err.add_note("its parameters are: " + all);
    }
    throw err;
  }

  Params params(block_name, block_loc, base_dir, cache);
  for (const auto& spec : info.params) {
    auto it = given.find(spec.name);
    Value v;
    if (it != given.end()) {
      const std::string where = "block '" + block_name + "', parameter '" + spec.name + "'";
      const bool text = spec.type == ParamType::String || spec.type == ParamType::Path;
      if (text && it->second.expr.kind == ParamExpr::Kind::List) {
        throw InputError(it->second.expr.loc, where + ": expected text, got a list",
                         {"'" + spec.name + "' is one text: " + spec.doc});
      }
      v = evaluate(it->second.expr, spec.type, scope, where);
    } else if (!spec.default_yaml.empty()) {
      v = evaluate(parse_param_text(spec.default_yaml, block_loc), spec.type, scope);
    } else if (spec.required) {
      throw InputError(block_loc, "block '" + block_name + "' of type '" + info.type + "' needs parameter '" +
                                      spec.name + "' (" + spec.doc + ")");
    } else {
      continue;
    }
    check_against_spec(v, spec, block_name);
    params.set(spec.name, std::move(v));
  }
  std::map<std::string, double> scalars;
  for (const auto& [name, v] : scope) {
    if (v.is_scalar()) scalars[name] = v.numbers(0, 0);
  }
  params.set_diagram_parameters(std::move(scalars));
  return params;
}

Params params_from_yaml(const BlockInfo& info, const std::string& yaml, const std::string& block_name,
                        const std::string& base_dir, ResourceCache* cache) {
  const std::string file = "<params of " + block_name + ">";
  YAML::Node root = load_yaml_text(yaml.empty() ? "{}" : yaml, file);
  std::map<std::string, GivenParam> given;
  if (!root.IsNull()) {
    require_map(root, file, "block parameters");
    for (const auto& kv : root) {
      given[kv.first.Scalar()] = {parse_param_expr(kv.second, file), loc_of(kv.first, file)};
    }
  }
  return build_params(info, given, {}, block_name, {file, 1, 1}, base_dir, cache);
}

}  // namespace blocksim
