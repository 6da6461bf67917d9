#pragma once
// The compiled diagram: immutable structure shared by every run and thread (blocks, wiring, widths, execution
// order, sample times, parameter expressions). Everything that changes during a run lives in a Context.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "blocks/framework/block.hpp"
#include "blocks/framework/registry.hpp"
#include "scheduler/diagram_spec.hpp"
#include "scheduler/parameter_set.hpp"

namespace blocksim {

// A scope of diagram parameters: the top diagram (index 0) and one per subsystem instance.
struct ParamScope {
  int parent = -1;
  std::string prefix;  // "" for the top, "plant/" for a subsystem named plant
  std::vector<std::pair<std::string, ParamExpr>> defaults;  // the file's `parameters`, evaluated in this scope
  std::map<std::string, ParamExpr> overrides;  // the subsystem block's `parameters`, evaluated in the parent
};

struct FlatBlock {
  std::string name;  // full name: "plant/dyn"
  const BlockInfo* info = nullptr;
  std::map<std::string, GivenParam> params;
  int scope = 0;
  std::optional<SampleTimeSpec> sample_time;
  SourceLoc loc;
  std::string dir;  // folder of the file that defines it
};

// The CSV file a scope block writes, relative to the output directory: its `file`, or <name>.csv with the
// subsystem path flattened (plant/scope -> plant_scope.csv).
std::string scope_file(const FlatBlock& scope);

struct OutputRef {
  int block = -1;
  int port = -1;
  bool valid() const { return block >= 0; }
};

class Diagram {
 public:
  // Loads, flattens and compiles a diagram file. `base` replaces parameters before compiling (--set); it may
  // change widths, since it is applied before widths are inferred. Throws InputError.
  static std::shared_ptr<const Diagram> load(const std::string& path, const ParameterSet& base = {},
                                             const Registry& registry = builtin_registry());

  const std::string& name() const { return name_; }
  const std::string& file() const { return file_; }
  const SolverSpec& solver() const { return solver_; }
  int num_blocks() const { return static_cast<int>(blocks_.size()); }
  const FlatBlock& block(int b) const { return blocks_[static_cast<size_t>(b)]; }
  int find_block(const std::string& name) const;  // -1 if none
  // The order in which outputs are computed. A block whose state outputs others read before its feedthrough
  // inputs are ready (a plant that reports the torque its drives applied) is in it twice.
  const std::vector<int>& order() const { return order_; }
  OutputRef source(int b, int input) const { return sources_[static_cast<size_t>(b)][static_cast<size_t>(input)]; }
  int input_width(int b, int i) const { return in_w_[static_cast<size_t>(b)][static_cast<size_t>(i)]; }
  int output_width(int b, int o) const { return out_w_[static_cast<size_t>(b)][static_cast<size_t>(o)]; }
  const std::vector<int>& input_widths(int b) const { return in_w_[static_cast<size_t>(b)]; }
  const std::vector<int>& output_widths(int b) const { return out_w_[static_cast<size_t>(b)]; }
  const std::vector<std::string>& input_names(int b) const { return in_names_[static_cast<size_t>(b)]; }
  const std::vector<std::string>& output_names(int b) const { return out_names_[static_cast<size_t>(b)]; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  const ParameterSet& base_parameters() const { return base_; }
  // Diagram parameters of the top scope with their values in this compile.
  std::vector<std::pair<std::string, Value>> top_parameters() const;

  // Builds the block instances of one run: the compiled parameters with `extra` applied on top. Checks that
  // widths are unchanged (a parameter that reshapes a block needs a recompile: --set does that, PSO cannot).
  std::vector<std::unique_ptr<Block>> instantiate(const ParameterSet& extra = {}) const;

  // Checks that every target of `set` names a parameter of this diagram (with "did you mean").
  void check_targets(const ParameterSet& set) const;

 private:
  friend class DiagramCompiler;
  std::vector<ScopeValues> evaluate_scopes(const ParameterSet& set) const;
  std::vector<std::unique_ptr<Block>> build_blocks(const ParameterSet& set) const;

  std::string name_, file_;
  SolverSpec solver_;
  std::vector<ParamScope> scopes_;
  std::vector<FlatBlock> blocks_;
  std::vector<std::vector<OutputRef>> sources_;
  std::vector<std::vector<int>> in_w_, out_w_;
  std::vector<std::vector<std::string>> in_names_, out_names_;
  std::vector<int> order_;
  std::vector<std::string> warnings_;
  ParameterSet base_;
  mutable ResourceCache cache_;  // files loaded by blocks; thread-safe, shared by all runs
};

}  // namespace blocksim
