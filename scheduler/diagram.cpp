#include "scheduler/diagram.hpp"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <functional>
#include <queue>
#include <set>

#include "scheduler/flatten.hpp"
#include "util/number_format.hpp"

namespace blocksim {

namespace {

constexpr int kMaxWidth = 100000;  // a signal wider than this is a mistake, not a model

ParamExpr number_list(const Eigen::MatrixXd& m, bool is_matrix, const SourceLoc& loc) {
  ParamExpr e;
  e.kind = ParamExpr::Kind::List;
  e.loc = loc;
  auto num = [&](double v) {
    ParamExpr n;
    n.kind = ParamExpr::Kind::Number;
    n.number = v;
    n.loc = loc;
    return n;
  };
  if (m.size() == 1 && !is_matrix) return num(m(0, 0));
  if (!is_matrix) {
    for (Eigen::Index i = 0; i < m.size(); ++i) e.items.push_back(num(m.data()[i]));
    return e;
  }
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    ParamExpr row;
    row.kind = ParamExpr::Kind::List;
    row.loc = loc;
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.items.push_back(num(m(r, c)));
    e.items.push_back(std::move(row));
  }
  return e;
}

const ParamSpec* find_spec(const BlockInfo& info, const std::string& name) {
  for (const auto& s : info.params) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string port_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

// Diagram parameters are evaluated in file order; one that uses itself or a later one gets a message that
// says so, rather than "unknown parameter" for a name that is plainly in the file.
void check_defined_before(const ParamScope& scope, size_t index, const ParamExpr& expr) {
  const std::string& self = scope.defaults[index].first;
  for (const auto& ref : referenced_parameters(expr)) {
    if (ref == self) throw InputError(expr.loc, "parameter '" + self + "' refers to itself");
    for (size_t j = index + 1; j < scope.defaults.size(); ++j) {
      if (scope.defaults[j].first == ref) {
        throw InputError(expr.loc, "parameter '" + self + "' uses '$" + ref + "', which is defined after it",
                         {"a parameter can use only the parameters above it; reorder them"});
      }
    }
  }
}

// Scope outputs checked at compile time, so `validate` finds what `run` would: the label count, and a file
// that stays inside the output directory and is not written by two scopes (the second would replace the
// first).
void check_scopes(const Diagram& d) {
  std::map<std::string, int> writers;
  for (int b = 0; b < d.num_blocks(); ++b) {
    const FlatBlock& fb = d.block(b);
    if (fb.info->type != "scope") continue;
    int width = 0;
    for (int w : d.input_widths(b)) width += w;
    if (auto it = fb.params.find("labels"); it != fb.params.end()) {
      const Value v = evaluate(it->second.expr, ParamType::StringList, {});
      if (!v.texts.empty() && static_cast<int>(v.texts.size()) != width) {
        throw InputError(it->second.expr.loc, "scope '" + fb.name + "' logs " + std::to_string(width) +
                                                  " columns but has " + std::to_string(v.texts.size()) +
                                                  " labels");
      }
    }
    const std::string file = scope_file(fb);
    const SourceLoc loc = fb.params.count("file") ? fb.params.at("file").expr.loc : fb.loc;
    const std::filesystem::path p(file);
    bool escapes = p.is_absolute() || p.has_root_name() || file.back() == '/';
    for (const auto& part : p) escapes = escapes || part == "..";
    if (escapes) {
      throw InputError(loc,
                       "scope '" + fb.name + "': file '" + file +
                           "' must be a file name relative to the output directory (no '..', no leading '/')",
                       {"choose the folder with `blocksim run --out DIR`"});
    }
    const std::string key = p.lexically_normal().string();
    if (auto [it, fresh] = writers.emplace(key, b); !fresh) {
      throw InputError(
          loc, "scopes '" + d.block(it->second).name + "' and '" + fb.name + "' both write '" + key + "'",
          {"give one of them another file"});
    }
  }
}

}  // namespace

std::string scope_file(const FlatBlock& fb) {
  std::string file;
  if (auto it = fb.params.find("file"); it != fb.params.end()) file = it->second.expr.text;
  if (!file.empty()) return file;
  file = fb.name + ".csv";
  for (char& c : file) {
    if (c == '/') c = '_';  // plant/scope -> plant_scope.csv
  }
  return file;
}

class DiagramCompiler {
 public:
  static std::shared_ptr<const Diagram> compile(const std::string& path, const ParameterSet& base,
                                                const Registry& registry);
};

int Diagram::find_block(const std::string& name) const {
  for (size_t b = 0; b < blocks_.size(); ++b) {
    if (blocks_[b].name == name) return static_cast<int>(b);
  }
  return -1;
}

std::vector<std::pair<std::string, Value>> Diagram::top_parameters() const {
  const auto values = evaluate_scopes(base_);
  std::vector<std::pair<std::string, Value>> out;
  for (const auto& [name, e] : scopes_.front().defaults) out.emplace_back(name, values.front().at(name));
  return out;
}

void Diagram::check_targets(const ParameterSet& set) const {
  std::vector<std::string> block_names;
  for (const auto& b : blocks_) block_names.push_back(b.name);
  for (const auto& a : set.items()) {
    const ParsedTarget t = parse_target(a.target, a.loc);
    if (t.block.empty()) {
      std::vector<std::string> known;
      for (const auto& [name, e] : scopes_.front().defaults) known.push_back(name);
      if (std::find(known.begin(), known.end(), t.name) != known.end()) continue;
      InputError err(a.loc, "diagram '" + name_ + "' has no parameter '" + t.name + "'");
      std::string guess = closest_match(t.name, known);
      if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
      if (known.empty())
        err.add_note("it declares no parameters; set a block parameter with BLOCK.PARAM=VALUE");
      throw err;
    }
    const int b = find_block(t.block);
    if (b < 0) {
      InputError err(a.loc, "no block named '" + t.block + "' in diagram '" + name_ + "'");
      const std::string guess = closest_match(t.block, block_names);
      if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
      throw err;
    }
    const BlockInfo& info = *blocks_[static_cast<size_t>(b)].info;
    if (!find_spec(info, t.name)) {
      std::vector<std::string> known;
      for (const auto& s : info.params) known.push_back(s.name);
      InputError err(a.loc,
                     "block '" + t.block + "' of type '" + info.type + "' has no parameter '" + t.name + "'");
      const std::string guess = closest_match(t.name, known);
      if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
      throw err;
    }
  }
}

std::vector<ScopeValues> Diagram::evaluate_scopes(const ParameterSet& set) const {
  std::map<std::string, const ParamExpr*> top_overrides;
  for (const auto& a : set.items()) {
    if (a.target.find('.') == std::string::npos) top_overrides[a.target] = &a.value;
  }
  std::vector<ScopeValues> values(scopes_.size());
  for (size_t s = 0; s < scopes_.size(); ++s) {
    const ParamScope& scope = scopes_[s];
    ScopeValues& v = values[s];
    for (size_t i = 0; i < scope.defaults.size(); ++i) {
      const auto& [name, expr] = scope.defaults[i];
      if (s == 0) {
        auto it = top_overrides.find(name);
        const ParamExpr& e = it != top_overrides.end() ? *it->second : expr;
        check_defined_before(scope, i, e);
        v[name] = evaluate_numbers(e, v);
        continue;
      }
      auto it = scope.overrides.find(name);
      if (it != scope.overrides.end()) {
        v[name] = evaluate_numbers(it->second, values[static_cast<size_t>(scope.parent)]);
      } else {
        check_defined_before(scope, i, expr);
        v[name] = evaluate_numbers(expr, v);
      }
    }
  }
  return values;
}

std::vector<std::unique_ptr<Block>> Diagram::build_blocks(const ParameterSet& set) const {
  const std::vector<ScopeValues> scopes = evaluate_scopes(set);
  std::vector<std::vector<const Assignment*>> per_block(blocks_.size());
  for (const auto& a : set.items()) {
    const auto dot = a.target.find('.');
    if (dot == std::string::npos) continue;
    const ParsedTarget t = parse_target(a.target, a.loc);
    const int b = find_block(t.block);
    if (b >= 0) per_block[static_cast<size_t>(b)].push_back(&a);
  }
  std::vector<std::unique_ptr<Block>> out;
  out.reserve(blocks_.size());
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const FlatBlock& fb = blocks_[b];
    const ScopeValues& scope = scopes[static_cast<size_t>(fb.scope)];
    std::map<std::string, GivenParam> given = fb.params;
    for (const Assignment* a : per_block[b]) {
      const ParsedTarget t = parse_target(a->target, a->loc);
      const ParamSpec* spec = find_spec(*fb.info, t.name);
      if (!spec) continue;  // check_targets reports it
      if (t.index < 0) {
        given[t.name] = {a->value, a->loc};
        continue;
      }
      // One element of a vector parameter: evaluate the current value, replace the element.
      Value current;
      if (auto it = given.find(t.name); it != given.end())
        current = evaluate(it->second.expr, spec->type, scope);
      else if (!spec->default_yaml.empty())
        current = evaluate(parse_param_text(spec->default_yaml, fb.loc), spec->type, scope);
      else
        throw InputError(a->loc, "block '" + fb.name + "' has no value of '" + t.name + "' to index");
      if (current.kind != Value::Kind::Numbers)
        throw InputError(a->loc, "'" + t.name + "' is not a number list");
      if (t.index >= current.numbers.size()) {
        throw InputError(a->loc, "'" + a->target + "': index " + std::to_string(t.index) +
                                     " is out of range (" + t.name + " has " +
                                     std::to_string(current.numbers.size()) + " elements)");
      }
      const Value element = evaluate_numbers(a->value, scope);
      if (!element.is_scalar()) throw InputError(a->loc, "'" + a->target + "' takes one number");
      current.numbers.data()[t.index] = element.numbers(0, 0);
      given[t.name] = {number_list(current.numbers, current.is_matrix, a->loc), a->loc};
    }
    Params params = build_params(*fb.info, given, scope, fb.name, fb.loc, fb.dir, &cache_);
    out.push_back(fb.info->make(params));
  }
  return out;
}

std::vector<std::unique_ptr<Block>> Diagram::instantiate(const ParameterSet& extra) const {
  ParameterSet set = base_;
  set.append(extra);
  check_targets(extra);
  auto blocks = build_blocks(set);
  for (size_t b = 0; b < blocks.size(); ++b) {
    std::vector<int> in = in_w_[b];
    const auto& decl = blocks[b]->inputs();
    for (size_t i = 0; i < in.size(); ++i) {
      if (!sources_[b][i].valid()) in[i] = 0;
    }
    std::vector<int> out(out_w_[b].size(), 0);
    for (int round = 0; round < 3; ++round) blocks[b]->infer_widths(in, out);
    for (size_t o = 0; o < out.size(); ++o) {
      if (out[o] != 0 && out[o] != out_w_[b][o]) {
        throw InputError(blocks_[b].loc,
                         "block '" + blocks_[b].name + "': these parameters change the width of output '" +
                             out_names_[b][o] + "' from " + std::to_string(out_w_[b][o]) + " to " +
                             std::to_string(out[o]) + "; widths are fixed when the diagram is compiled");
      }
    }
    (void)decl;
    std::vector<int> fin = in_w_[b];
    for (size_t i = 0; i < fin.size(); ++i) {
      if (!sources_[b][i].valid()) fin[i] = 0;
    }
    blocks[b]->finalize(fin, out_w_[b]);
  }
  return blocks;
}

std::shared_ptr<const Diagram> Diagram::load(const std::string& path, const ParameterSet& base,
                                             const Registry& registry) {
  return DiagramCompiler::compile(path, base, registry);
}

std::shared_ptr<const Diagram> DiagramCompiler::compile(const std::string& path, const ParameterSet& base,
                                                        const Registry& registry) {
  FlatDiagram flat = flatten_diagram(path, registry);
  auto d = std::make_shared<Diagram>();
  d->name_ = flat.name;
  d->file_ = flat.file;
  d->solver_ = flat.solver;
  d->scopes_ = std::move(flat.scopes);
  d->blocks_ = std::move(flat.blocks);
  d->base_ = base;
  const size_t n = d->blocks_.size();
  if (n == 0) throw InputError({path, 1, 1}, "the diagram has no blocks");

  // Blocks whose input count follows the wiring (scope): count the uN they receive.
  for (size_t b = 0; b < n; ++b) {
    FlatBlock& fb = d->blocks_[b];
    if (!fb.info->inputs_from_wiring || fb.params.count("inputs")) continue;
    int highest = 0;
    for (const auto& e : flat.edges) {
      if (e.to.block != static_cast<int>(b)) continue;
      int k = 1;
      if (!e.to.port.empty()) {
        if (e.to.port.size() < 2 || e.to.port[0] != 'u' ||
            !std::all_of(e.to.port.begin() + 1, e.to.port.end(),
                         [](char c) { return c >= '0' && c <= '9'; }) ||
            e.to.port.size() > 7) {
          throw InputError(e.to.loc,
                           "block '" + fb.name + "' has inputs u1, u2, …; '" + e.to.port + "' is not one");
        }
        k = std::stoi(e.to.port.substr(1));
      }
      highest = std::max(highest, k);
    }
    ParamExpr count;
    count.kind = ParamExpr::Kind::Number;
    count.number = std::max(highest, 1);
    count.loc = fb.loc;
    fb.params["inputs"] = {count, fb.loc};
  }

  d->check_targets(base);
  auto blocks = d->build_blocks(base);

  // Ports.
  d->in_names_.resize(n);
  d->out_names_.resize(n);
  for (size_t b = 0; b < n; ++b) {
    for (const auto& p : blocks[b]->inputs()) d->in_names_[b].push_back(p.name);
    for (const auto& p : blocks[b]->outputs_decl()) d->out_names_[b].push_back(p.name);
  }
  auto resolve = [&](const FlatEndpoint& ep, bool input) -> int {
    const auto& names =
        input ? d->in_names_[static_cast<size_t>(ep.block)] : d->out_names_[static_cast<size_t>(ep.block)];
    const std::string& bname = d->blocks_[static_cast<size_t>(ep.block)].name;
    const char* dir = input ? "input" : "output";
    if (ep.port.empty()) {
      if (names.size() == 1) return 0;
      throw InputError(ep.loc,
                       "block '" + bname + "' has " + std::to_string(names.size()) + " " + dir +
                           "s; name one as " + bname + ".PORT",
                       {std::string("its ") + dir + "s are: " + port_list(names)});
    }
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == ep.port) return static_cast<int>(i);
    }
    InputError err(ep.loc, "block '" + bname + "' has no " + dir + " port '" + ep.port + "'");
    const std::string guess = closest_match(ep.port, names);
    if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
    err.add_note(std::string("its ") + dir + "s are: " + port_list(names));
    throw err;
  };
  d->sources_.resize(n);
  std::vector<std::vector<SourceLoc>> wired_at(n);
  for (size_t b = 0; b < n; ++b) {
    d->sources_[b].assign(d->in_names_[b].size(), {});
    wired_at[b].assign(d->in_names_[b].size(), {});
  }
  std::vector<std::vector<char>> output_used(n);
  for (size_t b = 0; b < n; ++b) output_used[b].assign(d->out_names_[b].size(), 0);
  for (const auto& e : flat.edges) {
    const int op = resolve(e.from, false);
    const int ip = resolve(e.to, true);
    auto& slot = d->sources_[static_cast<size_t>(e.to.block)][static_cast<size_t>(ip)];
    if (slot.valid()) {
      throw InputError(e.to.loc,
                       "input '" + d->in_names_[static_cast<size_t>(e.to.block)][static_cast<size_t>(ip)] +
                           "' of block '" + d->blocks_[static_cast<size_t>(e.to.block)].name +
                           "' is already connected",
                       {"first connected at " +
                        to_string(wired_at[static_cast<size_t>(e.to.block)][static_cast<size_t>(ip)])});
    }
    slot = {e.from.block, op};
    wired_at[static_cast<size_t>(e.to.block)][static_cast<size_t>(ip)] = e.to.loc;
    output_used[static_cast<size_t>(e.from.block)][static_cast<size_t>(op)] = 1;
  }
  for (size_t b = 0; b < n; ++b) {
    const auto& decl = blocks[b]->inputs();
    for (size_t i = 0; i < decl.size(); ++i) {
      if (!d->sources_[b][i].valid() && !decl[i].optional) {
        throw InputError(d->blocks_[b].loc, "input '" + decl[i].name + "' of block '" + d->blocks_[b].name +
                                                "' is not connected");
      }
    }
    for (size_t o = 0; o < output_used[b].size(); ++o) {
      if (!output_used[b][o]) {
        d->warnings_.push_back(to_string(d->blocks_[b].loc) + ": warning: output '" + d->out_names_[b][o] +
                               "' of block '" + d->blocks_[b].name + "' is not connected to anything");
      }
    }
    if (blocks[b]->needs_sample_time() && !d->blocks_[b].sample_time) {
      throw InputError(d->blocks_[b].loc, "block '" + d->blocks_[b].name + "' of type '" +
                                              d->blocks_[b].info->type +
                                              "' needs a sample_time (its period in seconds)");
    }
  }

  // Widths: a monotone fixpoint (widths only grow), then every block checks its own.
  d->out_w_.resize(n);
  d->in_w_.resize(n);
  for (size_t b = 0; b < n; ++b) d->out_w_[b].assign(d->out_names_[b].size(), 0);
  auto gather_inputs = [&](size_t b) {
    std::vector<int> in(d->in_names_[b].size(), 0);
    for (size_t i = 0; i < in.size(); ++i) {
      const OutputRef s = d->sources_[b][i];
      if (s.valid()) in[i] = d->out_w_[static_cast<size_t>(s.block)][static_cast<size_t>(s.port)];
    }
    return in;
  };
  // A loop that no source of known width reaches (x' = -x) gets scalar signals, as in Simulink: unresolved
  // outputs become 1 wide and the fixpoint runs again (widths still only grow, so a wider source wins).
  // A worklist rather than sweeps over all blocks: a chain of n blocks written in reverse order settles in
  // O(n) visits, where sweeps took n rounds of n blocks (and stopped short after a fixed number of rounds).
  std::vector<std::vector<int>> consumers(n);  // blocks with an input wired from b
  for (size_t b = 0; b < n; ++b) {
    for (const OutputRef& s : d->sources_[b]) {
      if (s.valid()) consumers[static_cast<size_t>(s.block)].push_back(static_cast<int>(b));
    }
  }
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (auto& ws : d->out_w_)
        for (int& w : ws)
          if (w <= 0) w = 1;
    }
    std::deque<int> queue;
    std::vector<char> queued(n, 1);
    for (size_t b = 0; b < n; ++b) queue.push_back(static_cast<int>(b));
    auto enqueue = [&](int b) {
      if (!queued[static_cast<size_t>(b)]) queued[static_cast<size_t>(b)] = 1, queue.push_back(b);
    };
    while (!queue.empty()) {
      const auto b = static_cast<size_t>(queue.front());
      queue.pop_front();
      queued[b] = 0;
      const std::vector<int> in = gather_inputs(b);
      std::vector<int> out = d->out_w_[b];
      blocks[b]->infer_widths(in, out);
      bool changed = false;
      for (size_t o = 0; o < out.size(); ++o) {
        if (out[o] > kMaxWidth) {
          throw InputError(d->blocks_[b].loc, "output '" + d->out_names_[b][o] + "' of block '" +
                                                  d->blocks_[b].name + "' would be " +
                                                  std::to_string(out[o]) + " wide; the limit is " +
                                                  std::to_string(kMaxWidth));
        }
        if (out[o] > d->out_w_[b][o]) d->out_w_[b][o] = out[o], changed = true;
      }
      if (!changed) continue;
      enqueue(static_cast<int>(b));  // its own outputs are part of what it infers from
      for (int c : consumers[b]) enqueue(c);
    }
    bool resolved = true;
    for (const auto& ws : d->out_w_)
      for (int w : ws) resolved = resolved && w > 0;
    if (resolved) break;
  }
  for (size_t b = 0; b < n; ++b) {
    for (size_t o = 0; o < d->out_w_[b].size(); ++o) {
      if (d->out_w_[b][o] <= 0) {
        throw InputError(d->blocks_[b].loc,
                         "cannot infer the width of output '" + d->out_names_[b][o] + "' of block '" +
                             d->blocks_[b].name + "'",
                         {"nothing that feeds it has a known width; give a source an explicit vector value"});
      }
    }
  }
  for (size_t b = 0; b < n; ++b) {
    std::vector<int> in = gather_inputs(b);
    const auto& decl = blocks[b]->inputs();
    for (size_t i = 0; i < decl.size(); ++i) {
      const OutputRef s = d->sources_[b][i];
      if (s.valid() && decl[i].width != kInherit && decl[i].width != in[i]) {
        const std::string from = d->blocks_[static_cast<size_t>(s.block)].name + "." +
                                 d->out_names_[static_cast<size_t>(s.block)][static_cast<size_t>(s.port)];
        throw InputError(wired_at[b][i], "width mismatch: " + from + " has width " + std::to_string(in[i]) +
                                             " but " + d->blocks_[b].name + "." + decl[i].name +
                                             " takes width " + std::to_string(decl[i].width));
      }
    }
    blocks[b]->finalize(in, d->out_w_[b]);
    for (size_t i = 0; i < in.size(); ++i) {
      if (in[i] <= 0) in[i] = 1;  // an unconnected optional input the block did not size reads one zero
    }
    d->in_w_[b] = in;
  }

  // Execution order: topological over direct-feedthrough edges; a cycle is an algebraic loop. A block with
  // feedthrough inputs and outputs that read only its states (OutputPort::feedthrough false) gets a second,
  // early node n + b with no inputs: readers of those outputs wait for it, not for the block's own inputs.
  auto splits = [&](size_t b) {
    bool state_out = false, any_ft_in = false;
    for (const auto& o : blocks[b]->outputs_decl()) state_out = state_out || !o.feedthrough;
    for (const auto& i : blocks[b]->inputs()) any_ft_in = any_ft_in || i.feedthrough;
    return state_out && any_ft_in;
  };
  std::vector<std::vector<int>> succ(2 * n);
  std::vector<int> indeg(2 * n, 0);
  std::vector<char> early(n, 0);
  for (size_t b = 0; b < n; ++b) early[b] = splits(b) ? 1 : 0;
  for (size_t b = 0; b < n; ++b) {
    const auto& decl = blocks[b]->inputs();
    for (size_t i = 0; i < decl.size(); ++i) {
      const OutputRef s = d->sources_[b][i];
      if (s.valid() && decl[i].feedthrough) {
        const auto src = static_cast<size_t>(s.block);
        const bool from_early =
            early[src] && !blocks[src]->outputs_decl()[static_cast<size_t>(s.port)].feedthrough;
        succ[from_early ? n + src : src].push_back(static_cast<int>(b));
        ++indeg[b];
      }
    }
  }
  for (size_t b = 0; b < n; ++b) {
    if (!early[b]) indeg[n + b] = -1;  // no early node
  }
  // Smallest index first: order follows the file where the data flow allows it (stable, readable). A heap,
  // so that thousands of independent blocks do not make this quadratic.
  // Early nodes sort before every block (index n + b is larger, so they are keyed by b − n here).
  auto key = [&](int node) { return node >= static_cast<int>(n) ? node - 2 * static_cast<int>(n) : node; };
  auto later = [&](int a, int b) { return key(a) > key(b); };
  std::priority_queue<int, std::vector<int>, decltype(later)> ready(later);
  for (size_t b = 0; b < 2 * n; ++b) {
    if (indeg[b] == 0) ready.push(static_cast<int>(b));
  }
  std::vector<int> order;
  size_t placed = 0;
  while (!ready.empty()) {
    const int node = ready.top();
    ready.pop();
    order.push_back(node % static_cast<int>(n));
    if (node < static_cast<int>(n)) ++placed;
    for (int s : succ[static_cast<size_t>(node)]) {
      if (--indeg[static_cast<size_t>(s)] == 0) ready.push(s);
    }
  }
  if (placed != n) {
    // Walk backwards along feedthrough inputs among the blocks left: that finds a cycle.
    std::vector<int> left;
    for (size_t b = 0; b < n; ++b) {
      if (indeg[b] > 0) left.push_back(static_cast<int>(b));
    }
    std::vector<int> path;
    std::vector<int> pos(n, -1);
    int cur = left.front();
    while (pos[static_cast<size_t>(cur)] < 0) {
      pos[static_cast<size_t>(cur)] = static_cast<int>(path.size());
      path.push_back(cur);
      const auto& decl = blocks[static_cast<size_t>(cur)]->inputs();
      int next = -1;
      for (size_t i = 0; i < decl.size() && next < 0; ++i) {
        const OutputRef s = d->sources_[static_cast<size_t>(cur)][i];
        if (s.valid() && decl[i].feedthrough && indeg[static_cast<size_t>(s.block)] > 0 &&
            !(early[static_cast<size_t>(s.block)] &&
              !blocks[static_cast<size_t>(s.block)]->outputs_decl()[static_cast<size_t>(s.port)].feedthrough))
          next = s.block;
      }
      cur = next;
    }
    std::vector<int> cycle(path.begin() + pos[static_cast<size_t>(cur)], path.end());
    std::reverse(cycle.begin(), cycle.end());  // in signal-flow order
    // Start at the block written first in the file, so the message reads the way the user wrote the loop.
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string names;
    for (int b : cycle) names += d->blocks_[static_cast<size_t>(b)].name + " -> ";
    names += d->blocks_[static_cast<size_t>(cycle.front())].name;
    throw InputError(d->blocks_[static_cast<size_t>(cycle.front())].loc, "algebraic loop: " + names,
                     {"every block in it passes its input straight to its output; break the loop with an "
                      "integrator, a unit_delay or a memory-like block"});
  }
  d->order_ = std::move(order);
  check_scopes(*d);
  return d;
}

}  // namespace blocksim
