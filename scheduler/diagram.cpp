#include "scheduler/diagram.hpp"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <functional>
#include <numeric>
#include <queue>
#include <set>

#include "scheduler/flatten.hpp"
#include "scheduler/solver.hpp"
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

int Diagram::find_block(const std::string& name) const {
  for (size_t b = 0; b < blocks_.size(); ++b) {
    if (blocks_[b].def.name == name) return static_cast<int>(b);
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
  for (const auto& b : blocks_) block_names.push_back(b.def.name);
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
    const BlockInfo& info = *block(static_cast<size_t>(b)).info;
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

std::vector<std::unique_ptr<Block>> Diagram::build_blocks(const ParameterSet& set,
                                                          std::vector<Params>& params,
                                                          std::vector<BlockTiming>& timing) const {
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
  params.clear();
  params.reserve(blocks_.size());
  timing.assign(blocks_.size(), {});
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const FlatBlock& fb = blocks_[b].def;
    const ScopeValues& scope = scopes[static_cast<size_t>(fb.scope)];
    if (fb.sample_time) {
      const SampleTimeSpec st = evaluate_sample_time(*fb.sample_time, scope);
      timing[b] = {st.period, st.offset};
    }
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
    params.push_back(build_params(*fb.info, given, scope, fb.name, fb.loc, fb.dir, &cache_));
    out.push_back(fb.info->make(params.back()));
  }
  return out;
}

std::vector<std::unique_ptr<Block>> Diagram::instantiate(const ParameterSet& extra,
                                                         std::vector<BlockTiming>* timing) const {
  ParameterSet set = base_;
  set.append(extra);
  check_targets(extra);
  std::vector<Params> params;
  std::vector<BlockTiming> times;
  auto blocks = build_blocks(set, params, times);
  // The compiled parameters give the compiled widths; only other values can reshape a block.
  const bool may_reshape = !extra.items().empty();
  for (size_t b = 0; b < blocks.size(); ++b) {
    const CompiledBlock& cb = blocks_[b];
    std::vector<int> in = cb.in_w;
    for (size_t i = 0; i < in.size(); ++i) {
      if (!cb.sources[i].valid()) in[i] = 0;
    }
    if (may_reshape) {
      std::vector<int> out(cb.out_w.size(), 0);
      for (int round = 0; round < 3; ++round) blocks[b]->infer_widths(in, out);
      for (size_t o = 0; o < out.size(); ++o) {
        if (out[o] != 0 && out[o] != cb.out_w[o]) {
          throw InputError(cb.def.loc,
                           block_prefix(cb.def.name) + "these parameters change the width of output '" +
                               cb.out_names[o] + "' from " + std::to_string(cb.out_w[o]) + " to " +
                               std::to_string(out[o]) + "; widths are fixed when the diagram is compiled");
        }
      }
    }
    blocks[b]->finalize(in, cb.out_w, params[b]);
    if (cb.discrete) blocks[b]->check_period(times[b].period, params[b]);  // this run's period
  }
  if (timing != nullptr) *timing = std::move(times);
  return blocks;
}

// The compiler: named passes over one CompiledBlock record per block, in this order (each may throw
// InputError): count_wired_inputs, build the block instances of the compiled parameters, resolve_ports,
// infer_widths, finalize_widths, order_blocks (and report_algebraic_loop when it cannot place them all),
// lay_out_scopes, lay_out_signals.
class DiagramCompiler {
 public:
  static std::shared_ptr<const Diagram> compile(const std::string& path, const ParameterSet& base,
                                                const Registry& registry);

 private:
  DiagramCompiler(FlatDiagram flat, const ParameterSet& base);

  void count_wired_inputs();
  void resolve_ports();
  void infer_widths();
  void finalize_widths();
  void check_atol(size_t b);
  bool order_blocks();
  void order_with_loops();
  [[noreturn]] void report_algebraic_loop() const;
  void lay_out_scopes();
  void lay_out_signals();
  void check_groups() const;
  void lay_out_groups();
  // Is block b in a triggered subsystem (whose blocks run at its edges, not at sample times)?
  bool triggered(size_t b) const {
    const int g = rec(b).def.group;
    return g >= 0 && d_->groups_[static_cast<size_t>(g)].trigger;
  }

  CompiledBlock& rec(size_t b) { return d_->blocks_[b]; }
  const CompiledBlock& rec(size_t b) const { return d_->blocks_[b]; }
  size_t resolve_port(const FlatEndpoint& ep, bool input) const;
  std::vector<int> gather_input_widths(size_t b) const;
  // Does a feedthrough input wired from `s` wait only for the early node of s's block (s is a state output
  // of a block with an EarlyOutputs entry)?
  bool reads_early(const OutputRef& s) const {
    return early_[s.block] && !blocks_[s.block]->output_ports()[s.port].feedthrough;
  }
  // The order's entry of an ordering node: n + b is block b's early node.
  OrderEntry entry(size_t node) const {
    if (node >= n_) return {node - n_, Phase::EarlyOutputs};
    return {node, early_[node] ? Phase::LateOutputs : Phase::Outputs};
  }

  std::shared_ptr<Diagram> d_;
  size_t n_ = 0;
  std::vector<FlatEdge> edges_;
  std::vector<std::unique_ptr<Block>> blocks_;  // instances of the compiled parameters
  std::vector<Params> params_;                  // what each was built from, for its finalize()
  std::vector<std::vector<SourceLoc>> wired_at_;
  std::vector<char> early_;  // per block: has an early node for its state outputs
  std::vector<int> indeg_;   // per ordering node, after order_blocks: > 0 where a block was not placed
  std::vector<std::vector<size_t>> succ_;  // per ordering node: the nodes whose feedthrough inputs it feeds
};

DiagramCompiler::DiagramCompiler(FlatDiagram flat, const ParameterSet& base)
    : d_(std::make_shared<Diagram>()) {
  d_->name_ = flat.name;
  d_->file_ = flat.file;
  d_->solver_ = flat.solver;
  d_->solve_loops_ = flat.solve_loops;
  d_->scopes_ = std::move(flat.scopes);
  d_->base_ = base;
  edges_ = std::move(flat.edges);
  d_->groups_ = std::move(flat.groups);
  n_ = flat.blocks.size();
  d_->blocks_.resize(n_);
  for (size_t b = 0; b < n_; ++b) {
    CompiledBlock& cb = rec(b);
    cb.def = std::move(flat.blocks[b]);
    cb.discrete = cb.def.sample_time.has_value();
  }
}

std::shared_ptr<const Diagram> Diagram::load(const std::string& path, const ParameterSet& base,
                                             const Registry& registry) {
  return DiagramCompiler::compile(path, base, registry);
}

std::shared_ptr<const Diagram> DiagramCompiler::compile(const std::string& path, const ParameterSet& base,
                                                        const Registry& registry) {
  DiagramCompiler c(flatten_diagram(path, registry), base);
  if (c.n_ == 0) throw InputError({path, 1, 1}, "the diagram has no blocks");
  c.count_wired_inputs();
  c.d_->check_targets(base);
  std::vector<BlockTiming> timing;
  c.blocks_ = c.d_->build_blocks(base, c.params_, timing);
  for (size_t b = 0; b < c.n_; ++b) {  // the compiled sample times, with the base parameters
    CompiledBlock& cb = c.rec(b);
    cb.period = timing[b].period, cb.offset = timing[b].offset;
    if (cb.def.sample_time) cb.def.sample_time->period = cb.period, cb.def.sample_time->offset = cb.offset;
  }
  c.resolve_ports();
  c.infer_widths();
  c.finalize_widths();
  c.check_groups();
  if (!c.order_blocks()) {
    if (!c.d_->solve_loops_) c.report_algebraic_loop();
    c.order_with_loops();
  }
  c.lay_out_scopes();
  c.lay_out_signals();
  c.lay_out_groups();
  for (std::string& w : solver_warnings(c.d_->solver_)) c.d_->warnings_.push_back(std::move(w));
  return c.d_;
}

// Blocks whose input count follows the wiring (scope): count the uN they receive.
void DiagramCompiler::count_wired_inputs() {
  for (size_t b = 0; b < n_; ++b) {
    FlatBlock& fb = rec(b).def;
    if (!fb.info->inputs_from_wiring || fb.params.count("inputs")) continue;
    int highest = 0;
    for (const auto& e : edges_) {
      if (e.to.block != b) continue;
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
}

size_t DiagramCompiler::resolve_port(const FlatEndpoint& ep, bool input) const {
  const CompiledBlock& cb = rec(ep.block);
  const auto& names = input ? cb.in_names : cb.out_names;
  const std::string& bname = cb.def.name;
  const char* dir = input ? "input" : "output";
  if (ep.port.empty()) {
    if (names.size() == 1) return 0;
    throw InputError(ep.loc,
                     "block '" + bname + "' has " + std::to_string(names.size()) + " " + dir +
                         "s; name one as " + bname + ".PORT",
                     {std::string("its ") + dir + "s are: " + port_list(names)});
  }
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == ep.port) return i;
  }
  InputError err(ep.loc, "block '" + bname + "' has no " + dir + " port '" + ep.port + "'");
  const std::string guess = closest_match(ep.port, names);
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  err.add_note(std::string("its ") + dir + "s are: " + port_list(names));
  throw err;
}

// Port names from the block instances, every connection to its (block, port) pair, and the checks of the
// wiring: one source per input, required inputs connected, unconnected outputs (a warning), sample times.
void DiagramCompiler::resolve_ports() {
  wired_at_.resize(n_);
  std::vector<std::vector<char>> output_used(n_);
  for (size_t b = 0; b < n_; ++b) {
    CompiledBlock& cb = rec(b);
    for (const auto& p : blocks_[b]->input_ports()) cb.in_names.push_back(p.name);
    for (const auto& p : blocks_[b]->output_ports()) cb.out_names.push_back(p.name);
    cb.sources.assign(cb.in_names.size(), {});
    wired_at_[b].assign(cb.in_names.size(), {});
    output_used[b].assign(cb.out_names.size(), 0);
  }
  for (const auto& e : edges_) {
    const size_t op = resolve_port(e.from, false);
    const size_t ip = resolve_port(e.to, true);
    CompiledBlock& to = rec(e.to.block);
    OutputRef& src = to.sources[ip];
    if (src.valid()) {
      throw InputError(e.to.loc,
                       "input '" + to.in_names[ip] + "' of block '" + to.def.name + "' is already connected",
                       {"first connected at " + to_string(wired_at_[e.to.block][ip])});
    }
    src = {e.from.block, op};
    wired_at_[e.to.block][ip] = e.to.loc;
    output_used[e.from.block][op] = 1;
  }
  for (size_t b = 0; b < n_; ++b) {
    const CompiledBlock& cb = rec(b);
    const auto& decl = blocks_[b]->input_ports();
    for (size_t i = 0; i < decl.size(); ++i) {
      if (!cb.sources[i].valid() && !decl[i].optional) {
        throw InputError(cb.def.loc,
                         "input '" + decl[i].name + "' of block '" + cb.def.name + "' is not connected");
      }
    }
    for (size_t o = 0; o < output_used[b].size(); ++o) {
      if (!output_used[b][o]) {
        d_->warnings_.push_back(to_string(cb.def.loc) + ": warning: output '" + cb.out_names[o] +
                                "' of block '" + cb.def.name + "' is not connected to anything");
      }
    }
    if (cb.def.info->sample_time == SampleTime::Discrete && !cb.def.sample_time && !triggered(b)) {
      throw InputError(cb.def.loc, "block '" + cb.def.name + "' of type '" + cb.def.info->type +
                                       "' needs a sample_time (its period in seconds)");
    }
  }
}

std::vector<int> DiagramCompiler::gather_input_widths(size_t b) const {
  const CompiledBlock& cb = rec(b);
  std::vector<int> in(cb.in_names.size(), 0);
  for (size_t i = 0; i < in.size(); ++i) {
    const OutputRef s = cb.sources[i];
    if (s.valid()) in[i] = rec(s.block).out_w[s.port];
  }
  return in;
}

// Output widths: a monotone fixpoint (widths only grow). A loop that no source of known width reaches
// (x' = -x) gets scalar signals, as in Simulink: unresolved outputs become 1 wide and the fixpoint runs again
// (widths still only grow, so a wider source wins). A worklist rather than sweeps over all blocks: a chain of
// n blocks written in reverse order settles in O(n) visits, where sweeps took n rounds of n blocks.
void DiagramCompiler::infer_widths() {
  std::vector<std::vector<size_t>> consumers(n_);  // blocks with an input wired from b
  for (size_t b = 0; b < n_; ++b) {
    rec(b).out_w.assign(rec(b).out_names.size(), 0);
    for (const OutputRef& s : rec(b).sources) {
      if (s.valid()) consumers[s.block].push_back(b);
    }
  }
  auto all_resolved = [&] {
    for (const auto& cb : d_->blocks_)
      for (int w : cb.out_w)
        if (w <= 0) return false;
    return true;
  };
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (auto& cb : d_->blocks_)
        for (int& w : cb.out_w)
          if (w <= 0) w = 1;
    }
    std::deque<size_t> queue;
    std::vector<char> queued(n_, 1);
    for (size_t b = 0; b < n_; ++b) queue.push_back(b);
    auto enqueue = [&](size_t b) {
      if (!queued[b]) queued[b] = 1, queue.push_back(b);
    };
    while (!queue.empty()) {
      const size_t b = queue.front();
      queue.pop_front();
      queued[b] = 0;
      CompiledBlock& cb = rec(b);
      const std::vector<int> in = gather_input_widths(b);
      std::vector<int> out = cb.out_w;
      blocks_[b]->infer_widths(in, out);
      bool changed = false;
      for (size_t o = 0; o < out.size(); ++o) {
        if (out[o] > kMaxWidth) {
          throw InputError(cb.def.loc, "output '" + cb.out_names[o] + "' of block '" + cb.def.name +
                                           "' would be " + std::to_string(out[o]) + " wide; the limit is " +
                                           std::to_string(kMaxWidth));
        }
        if (out[o] > cb.out_w[o]) cb.out_w[o] = out[o], changed = true;
      }
      if (!changed) continue;
      enqueue(b);  // its own outputs are part of what it infers from
      for (size_t c : consumers[b]) enqueue(c);
    }
    if (all_resolved()) break;
  }
  for (const auto& cb : d_->blocks_) {
    for (size_t o = 0; o < cb.out_w.size(); ++o) {
      if (cb.out_w[o] <= 0) {
        throw InputError(
            cb.def.loc,
            "cannot infer the width of output '" + cb.out_names[o] + "' of block '" + cb.def.name + "'",
            {"nothing that feeds it has a known width; give a source an explicit vector value"});
      }
    }
  }
}

// A block's own `atol` has one value, or one per continuous state.
void DiagramCompiler::check_atol(size_t b) {
  const FlatBlock& def = rec(b).def;
  const int nx = blocks_[b]->num_continuous_states();
  if (def.atol.empty()) return;
  const SolverInfo* solver = find_solver(d_->solver_.method);
  if (solver != nullptr && solver->fixed_step) {
    d_->warnings_.push_back(to_string(def.atol_loc) + ": warning: solver " + d_->solver_.method +
                            " ignores the atol of block '" + def.name +
                            "' (it applies to the variable-step solvers dopri5, bdf and adams)");
  }
  if (nx == 0)
    throw InputError(def.atol_loc,
                     block_prefix(def.name) + "atol is given, but the block has no continuous states");
  if (def.atol.size() != 1 && def.atol.size() != static_cast<size_t>(nx)) {
    throw InputError(def.atol_loc, block_prefix(def.name) + "atol has " + std::to_string(def.atol.size()) +
                                       " values; the block has " + std::to_string(nx) +
                                       " continuous states (give one value, or one per state)");
  }
}

// Every block checks its input widths against its declared ones and its own (finalize); the input widths are
// the ones it settled on (an unconnected optional input the block did not size reads one zero).
void DiagramCompiler::finalize_widths() {
  for (size_t b = 0; b < n_; ++b) {
    CompiledBlock& cb = rec(b);
    std::vector<int> in = gather_input_widths(b);
    const auto& decl = blocks_[b]->input_ports();
    for (size_t i = 0; i < decl.size(); ++i) {
      const OutputRef s = cb.sources[i];
      if (s.valid() && decl[i].width != kInherit && decl[i].width != in[i]) {
        const std::string from = rec(s.block).def.name + "." + rec(s.block).out_names[s.port];
        throw InputError(wired_at_[b][i], "width mismatch: " + from + " has width " + std::to_string(in[i]) +
                                              " but " + cb.def.name + "." + decl[i].name + " takes width " +
                                              std::to_string(decl[i].width));
      }
    }
    blocks_[b]->finalize(in, cb.out_w, params_[b]);
    if (cb.discrete) blocks_[b]->check_period(cb.period, params_[b]);
    for (int& w : in) {
      if (w <= 0) w = 1;
    }
    cb.in_w = std::move(in);
    check_atol(b);
  }
}

// The blocks of a triggered subsystem run at its trigger edges only: none may integrate (a continuous state
// would have no time to advance in) or keep a sample time of its own.
void DiagramCompiler::check_groups() const {
  for (size_t b = 0; b < n_; ++b) {
    if (!triggered(b)) continue;
    const FlatBlock& def = rec(b).def;
    const ExecGroup& g = d_->groups_[static_cast<size_t>(def.group)];
    if (blocks_[b]->num_continuous_states() > 0) {
      throw InputError(
          g.trigger_loc,
          "a trigger on a subsystem with continuous states: block '" + def.name + "' of type '" +
              def.info->type + "' integrates",
          {"'" + def.name + "' is defined at " + to_string(def.loc),
           "a triggered subsystem runs only at its edges; use discrete blocks (unit_delay, "
           "discrete_integrator) inside it, or `enable:` for a subsystem that runs while a signal "
           "is positive"});
    }
    if (def.sample_time) {
      throw InputError(def.sample_time->loc,
                       block_prefix(def.name) + "a block in the triggered subsystem '" + g.name +
                           "' runs at its trigger edges and takes no sample_time",
                       {"remove its sample_time"});
    }
  }
}

// Where each conditional subsystem's outports read, in the signal buffer (while_disabled: reset zeroes them).
void DiagramCompiler::lay_out_groups() {
  for (ExecGroup& g : d_->groups_) {
    for (const FlatEndpoint& ep : g.outports) {
      const size_t port = resolve_port(ep, false);
      const CompiledBlock& cb = rec(ep.block);
      g.outport_signals.emplace_back(cb.out_offset[port], static_cast<size_t>(cb.out_w[port]));
    }
  }
}

// Execution order: topological over direct-feedthrough edges; a cycle is an algebraic loop. A block with
// feedthrough inputs and outputs that read only its states (OutputPort::feedthrough false) gets a second,
// early node n + b with no inputs: readers of those outputs wait for it, not for the block's own inputs.
// The early node is the block's EarlyOutputs entry, its own node then its LateOutputs one (Phase); every
// other block's node is its Outputs entry. Returns false when some blocks could not be placed (an
// algebraic loop).
bool DiagramCompiler::order_blocks() {
  const size_t n = n_;
  early_.assign(n, 0);
  for (size_t b = 0; b < n; ++b) {
    bool state_out = false, any_ft_in = false;
    for (const auto& o : blocks_[b]->output_ports()) state_out = state_out || !o.feedthrough;
    for (const auto& i : blocks_[b]->input_ports()) any_ft_in = any_ft_in || i.feedthrough;
    early_[b] = state_out && any_ft_in ? 1 : 0;
  }
  std::vector<std::vector<size_t>>& succ = succ_;
  succ.assign(2 * n, {});
  indeg_.assign(2 * n, 0);
  for (size_t b = 0; b < n; ++b) {
    const auto& decl = blocks_[b]->input_ports();
    for (size_t i = 0; i < decl.size(); ++i) {
      const OutputRef s = rec(b).sources[i];
      if (s.valid() && decl[i].feedthrough) {
        succ[reads_early(s) ? n + s.block : s.block].push_back(b);
        ++indeg_[b];
      }
    }
  }
  for (size_t b = 0; b < n; ++b) {
    if (!early_[b]) indeg_[n + b] = -1;  // no early node
  }
  // Smallest index first: order follows the file where the data flow allows it (stable, readable). A heap,
  // so that thousands of independent blocks do not make this quadratic. Early nodes sort before every block.
  auto rank = [n](size_t node) { return node >= n ? node - n : node + n; };
  auto later = [&](size_t a, size_t b) { return rank(a) > rank(b); };
  std::priority_queue<size_t, std::vector<size_t>, decltype(later)> ready(later);
  for (size_t node = 0; node < 2 * n; ++node) {
    if (indeg_[node] == 0) ready.push(node);
  }
  std::vector<OrderEntry> order;
  size_t placed = 0;
  while (!ready.empty()) {
    const size_t node = ready.top();
    ready.pop();
    order.push_back(entry(node));
    if (node < n) ++placed;
    for (size_t s : succ[node]) {
      if (--indeg_[s] == 0) ready.push(s);
    }
  }
  d_->order_ = std::move(order);
  return placed == n;
}

// Walks backwards along feedthrough inputs among the blocks order_blocks could not place: that finds a cycle,
// reported in signal-flow order from the block written first in the file.
void DiagramCompiler::report_algebraic_loop() const {
  constexpr size_t kNone = OutputRef::kNone;
  size_t cur = kNone;
  for (size_t b = 0; b < n_ && cur == kNone; ++b) {
    if (indeg_[b] > 0) cur = b;
  }
  std::vector<size_t> path;
  std::vector<size_t> pos(n_, kNone);
  while (pos[cur] == kNone) {
    pos[cur] = path.size();
    path.push_back(cur);
    const auto& decl = blocks_[cur]->input_ports();
    size_t next = kNone;
    for (size_t i = 0; i < decl.size() && next == kNone; ++i) {
      const OutputRef s = rec(cur).sources[i];
      if (s.valid() && decl[i].feedthrough && indeg_[s.block] > 0 && !reads_early(s)) next = s.block;
    }
    cur = next;
  }
  std::vector<size_t> cycle(path.begin() + static_cast<std::ptrdiff_t>(pos[cur]), path.end());
  std::reverse(cycle.begin(), cycle.end());  // in signal-flow order
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  std::string names;
  for (size_t b : cycle) names += rec(b).def.name + " -> ";
  names += rec(cycle.front()).def.name;
  throw InputError(rec(cycle.front()).def.loc, "algebraic loop: " + names,
                   {"every block in it passes its input straight to its output; break the loop with an "
                    "integrator, a unit_delay or a memory-like block",
                    "or set algebraic_loops: solve to solve it by Newton's method"});
}

// The order when some blocks form algebraic loops to be solved (algebraic_loops: solve): each cycle of the
// feedthrough graph among the blocks order_blocks could not place is torn (plan_component) and becomes one
// unit, placed, like a block, once its inputs from outside are ready.
void DiagramCompiler::order_with_loops() {
  const size_t n = n_;
  std::vector<std::vector<size_t>> graph(n);  // block -> blocks, through inputs that wait for its full node
  std::vector<char> unplaced(n, 0);
  for (size_t b = 0; b < n; ++b) {
    unplaced[b] = indeg_[b] > 0 ? 1 : 0;
    for (size_t s : succ_[b]) graph[b].push_back(s);
  }
  const std::vector<std::vector<size_t>> cycles = find_cycles(graph, unplaced);
  std::vector<size_t> unit(2 * n);  // ordering node -> its unit: a loop is represented by its smallest block
  std::iota(unit.begin(), unit.end(), size_t{0});
  std::vector<int> loop_of(2 * n, -1);  // per representative
  std::vector<size_t> plan;
  std::vector<size_t> torn;
  for (const auto& comp : cycles) {
    AlgebraicLoop loop;
    plan_component(comp, graph, loop.blocks, torn);
    for (size_t b : comp) {
      if (rec(b).discrete) {
        throw InputError(rec(b).def.loc,
                         "algebraic loop through '" + rec(b).def.name + "', which has a sample_time",
                         {"a loop through a discrete block holds between its sample hits; algebraic_loops: "
                          "solve handles loops of continuous blocks only: break this one with a unit_delay"});
      }
      unit[b] = comp.front();
      loop.names += (loop.names.empty() ? "" : ", ") + rec(b).def.name;
    }
    // The outputs of the torn blocks that the loop's own feedthrough inputs read are the unknowns; those
    // inputs read z.
    for (size_t t : torn) {
      std::vector<std::vector<AlgebraicLoop::TornInput>> readers(rec(t).out_names.size());
      for (size_t b : comp) {
        const auto& decl = blocks_[b]->input_ports();
        for (size_t i = 0; i < decl.size(); ++i) {
          const OutputRef s = rec(b).sources[i];
          if (s.valid() && s.block == t && decl[i].feedthrough && !reads_early(s))
            readers[s.port].push_back({b, i, 0});
        }
      }
      for (size_t p = 0; p < readers.size(); ++p) {
        if (readers[p].empty()) continue;
        for (auto ti : readers[p]) ti.tear = loop.tears.size(), loop.torn_inputs.push_back(ti);
        loop.tears.push_back({t, p});
      }
    }
    loop_of[comp.front()] = static_cast<int>(d_->loops_.size());
    d_->loops_.push_back(std::move(loop));
  }
  // Kahn's algorithm over the units, smallest representative first (rank as in order_blocks).
  std::vector<int> deg(2 * n, 0);
  const auto exists = [&](size_t node) { return node < n || early_[node - n]; };
  for (size_t node = 0; node < 2 * n; ++node) {
    if (!exists(node)) continue;
    for (size_t s : succ_[node]) {
      if (unit[s] != unit[node]) ++deg[unit[s]];
    }
  }
  auto rank = [n](size_t node) { return node >= n ? node - n : node + n; };
  auto later = [&](size_t a, size_t b) { return rank(a) > rank(b); };
  std::priority_queue<size_t, std::vector<size_t>, decltype(later)> ready(later);
  for (size_t node = 0; node < 2 * n; ++node) {
    if (exists(node) && unit[node] == node && deg[node] == 0) ready.push(node);
  }
  std::vector<OrderEntry> order;
  const auto release = [&](size_t node) {
    for (size_t s : succ_[node]) {
      if (unit[s] != unit[node] && --deg[unit[s]] == 0) ready.push(unit[s]);
    }
  };
  size_t placed = 0;
  while (!ready.empty()) {
    const size_t node = ready.top();
    ready.pop();
    if (loop_of[node] >= 0) {
      AlgebraicLoop& loop = d_->loops_[static_cast<size_t>(loop_of[node])];
      loop.position = order.size();
      for (size_t b : loop.blocks) order.push_back(entry(b));
      for (size_t b : loop.blocks) release(b);
      placed += loop.blocks.size();
      continue;
    }
    order.push_back(entry(node));
    if (node < n) ++placed;
    release(node);
  }
  if (placed != n) throw std::logic_error("order_with_loops: a cycle left after tearing");
  d_->order_ = std::move(order);
  // The Engine walks the order and the loops together.
  std::sort(d_->loops_.begin(), d_->loops_.end(),
            [](const AlgebraicLoop& a, const AlgebraicLoop& b) { return a.position < b.position; });
}

// A scope's `format:`, `mat_version:` and `compression:`; the file's extension follows a binary format.
static void lay_out_log_format(const FlatBlock& fb, ScopeLayout& layout) {
  const std::string prefix = "scope '" + fb.name + "': ";
  if (auto it = fb.params.find("format"); it != fb.params.end()) {
    try {
      layout.format = require_log_format(it->second.expr.text, it->second.expr.loc);
    } catch (const InputError& e) {
      InputError err(e.loc(), prefix + e.what(), e.notes());
      throw err;
    }
    layout.format_given = true;
  }
  if (auto it = fb.params.find("mat_version"); it != fb.params.end()) {
    const double v = evaluate(it->second.expr, ParamType::Real, {}).numbers(0, 0);
    if (v != 5 && v != 7.3)
      throw InputError(it->second.expr.loc, prefix + "mat_version must be 5 or 7.3");
    layout.options.mat_version = v == 5 ? MatVersion::V5 : MatVersion::V73;
  }
  if (auto it = fb.params.find("compression"); it != fb.params.end())
    layout.options.compression = static_cast<int>(evaluate(it->second.expr, ParamType::Integer, {}).numbers(0, 0));
  if (layout.format != LogFormat::Csv) layout.file = log_file_name(layout.file, layout.format);
}

// Each scope's log: its width, its labels (given, or named after the signals it reads) and its file. Checked
// here, so `validate` finds what `run` would: the label count, and a file that stays inside the output
// directory and is not written by two scopes (the second would replace the first).
void DiagramCompiler::lay_out_scopes() {
  std::map<std::string, size_t> writers;
  for (size_t b = 0; b < n_; ++b) {
    CompiledBlock& cb = rec(b);
    const FlatBlock& fb = cb.def;
    if (fb.info->role != BlockRole::Scope) continue;
    ScopeLayout layout;
    for (int w : cb.in_w) layout.width += w;
    if (auto it = fb.params.find("labels"); it != fb.params.end()) {
      const Value v = evaluate(it->second.expr, ParamType::StringList, {});
      if (!v.texts.empty() && static_cast<int>(v.texts.size()) != layout.width) {
        throw InputError(it->second.expr.loc, "scope '" + fb.name + "' logs " + std::to_string(layout.width) +
                                                  " columns but has " + std::to_string(v.texts.size()) +
                                                  " labels");
      }
      layout.labels = v.texts;
    }
    layout.file = scope_file(fb);
    lay_out_log_format(fb, layout);
    const SourceLoc loc = fb.params.count("file") ? fb.params.at("file").expr.loc : fb.loc;
    const std::filesystem::path p(layout.file);
    bool escapes = p.is_absolute() || p.has_root_name() || layout.file.back() == '/';
    for (const auto& part : p) escapes = escapes || part == "..";
    if (escapes) {
      throw InputError(loc,
                       "scope '" + fb.name + "': file '" + layout.file +
                           "' must be a file name relative to the output directory (no '..', no leading '/')",
                       {"choose the folder with `blocksim run --out DIR`"});
    }
    const std::string key = p.lexically_normal().string();
    if (auto [it, fresh] = writers.emplace(key, b); !fresh) {
      throw InputError(
          loc, "scopes '" + rec(it->second).def.name + "' and '" + fb.name + "' both write '" + key + "'",
          {"give one of them another file"});
    }
    if (layout.labels.empty()) {
      for (size_t i = 0; i < cb.in_w.size(); ++i) {
        const OutputRef src = cb.sources[i];
        const std::string base = rec(src.block).def.name + "." + rec(src.block).out_names[src.port];
        const int w = cb.in_w[i];
        if (w == 1)
          layout.labels.push_back(base);
        else
          for (int k = 0; k < w; ++k) layout.labels.push_back(base + "[" + std::to_string(k) + "]");
      }
    }
    cb.scope = std::move(layout);
  }
}

// The signal buffer of a Context: every output port, contiguous per block, then one zero region per
// unconnected optional input.
void DiagramCompiler::lay_out_signals() {
  size_t pos = 0;
  for (auto& cb : d_->blocks_) {
    cb.out_begin = pos;
    for (int w : cb.out_w) cb.out_offset.push_back(pos), pos += static_cast<size_t>(w);
    cb.out_size = pos - cb.out_begin;
  }
  for (auto& cb : d_->blocks_) {
    for (size_t i = 0; i < cb.in_w.size(); ++i) {
      const OutputRef s = cb.sources[i];
      if (s.valid()) {
        cb.in_offset.push_back(rec(s.block).out_offset[s.port]);
      } else {
        cb.in_offset.push_back(pos);  // zeros, never written
        pos += static_cast<size_t>(cb.in_w[i]);
      }
    }
  }
  d_->num_signals_ = pos;
}

}  // namespace blocksim
