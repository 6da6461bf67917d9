#pragma once
// The compiled diagram: immutable structure shared by every run and thread (blocks, wiring, widths, execution
// order, sample times, parameter expressions). Everything that changes during a run lives in a Context.
#include "scheduler/log_options.hpp"
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "blocks/framework/block.hpp"
#include "blocks/framework/registry.hpp"
#include "scheduler/algebraic_loop.hpp"
#include "scheduler/diagram_spec.hpp"
#include "scheduler/parameter_set.hpp"

namespace blocksim {

// A scope of diagram parameters: the top diagram (index 0) and one per subsystem instance.
struct ParamScope {
  int parent = -1;
  std::string prefix;  // "" for the top, "plant/" for a subsystem named plant
  std::vector<std::pair<std::string, ParamExpr>>
      defaults;                                // the file's `parameters`, evaluated in this scope
  std::map<std::string, ParamExpr> overrides;  // the subsystem block's `parameters`, evaluated in the parent
};

struct FlatBlock {
  std::string name;  // full name: "plant/dyn"
  const BlockInfo* info = nullptr;
  std::map<std::string, GivenParam> params;
  int scope = 0;
  std::optional<SampleTimeSpec> sample_time;
  std::vector<double> atol;  // BlockSpec::atol
  SourceLoc atol_loc;
  SourceLoc loc;
  std::string dir;  // folder of the file that defines it
  int group = -1;   // the innermost enabled or triggered subsystem it is in (Diagram::groups), -1: none
};

struct FlatEndpoint {
  size_t block = 0;  // index into FlatDiagram::blocks (the same in the Diagram)
  std::string port;  // as written; "" = the block's only port
  SourceLoc loc;
};

// An enabled and/or triggered subsystem (README, "Enabled and triggered subsystems"): the blocks inside it
// run only while its enable signal is > 0, or only at the edges of its trigger signal. Flattening records
// one per such subsystem instance and a control block (`NAME/@control`) whose inputs are its enable and
// trigger signals and whose zero-crossing surfaces are those signals, so that variable-step solvers land
// on their sign changes; the engine (scheduler/conditional.cpp) decides from them which blocks run.
struct ExecGroup {
  std::string name;     // the subsystem's full name: "plant/arm"
  int parent = -1;      // the enabled subsystem it is in (a triggered one contains no other)
  size_t control = 0;   // block index of its control block (inputs: enable and/or trigger, in that order)
  bool enable = false;  // has an enable input
  bool trigger = false;
  Crossing edge = Crossing::Rising;  // the trigger edges it runs at
  bool reset_outputs = false;        // while_disabled: reset (its outports read 0 while disabled)
  bool reset_states = false;   // on_enable: reset (its blocks' states restart from their initial values)
  SourceLoc loc, trigger_loc;  // the subsystem entry; its `trigger` value
  std::vector<FlatEndpoint> outports;                      // what its outports read, as flattened
  std::vector<std::pair<size_t, size_t>> outport_signals;  // (offset, width) of those in the signals
};

// The CSV file a scope block writes, relative to the output directory: its `file`, or <name>.csv with the
// subsystem path flattened (plant/scope -> plant_scope.csv).
std::string scope_file(const FlatBlock& scope);

struct OutputRef {
  static constexpr size_t kNone = static_cast<size_t>(-1);
  size_t block = kNone;
  size_t port = 0;
  bool valid() const { return block != kNone; }
};

// What a scope block logs, laid out at compile time: its file, one label per column after t, the width.
struct ScopeLayout {
  std::string file;                 // relative to the run's output directory
  std::vector<std::string> labels;  // one per logged column (after t)
  int width = 0;                    // columns after t: the sum of its input widths
  LogFormat format = LogFormat::Csv;  // its `format:` (the file's extension follows it)
  bool format_given = false;          // a `format:` was written (`run --log-format` changes only the others)
  LogOptions options;                 // `mat_version:`, `compression:`
};

// A block's sample time in one run, its sample_time evaluated with that run's parameters (0, 0: none).
struct BlockTiming {
  double period = 0, offset = 0;
};

// One block of the compiled diagram: its definition and everything the compiler decided about it.
struct CompiledBlock {
  FlatBlock def;
  std::vector<std::string> in_names, out_names;
  std::vector<OutputRef> sources;  // per input; invalid: an unconnected optional input (it reads zeros)
  std::vector<int> in_w, out_w;    // widths (an unconnected optional input: as finalize left it, at least 1)
  // The signal buffer of a Context: every output port at out_offset, then one zero region per unconnected
  // optional input. in_offset is where each input reads (its source's output, or its zero region).
  std::vector<size_t> out_offset, in_offset;
  size_t out_begin = 0, out_size = 0;  // all its outputs, contiguous
  bool discrete = false;               // has a sample_time
  double period = 0, offset = 0;
  std::optional<ScopeLayout> scope;  // a scope block's log
};

// What one entry of the execution order calls. Most blocks have one entry, Outputs. A block with outputs
// that read only its states and with feedthrough inputs (the plant) has two: EarlyOutputs, before anything
// that reads those outputs, and LateOutputs after its feedthrough inputs. What a block must do in each is
// stated once, at OutputPort::feedthrough (blocks/framework/block.hpp); the compiler (order_blocks) decides
// the entries, and the engine and its Jacobian read them as they are.
enum class Phase : unsigned char {
  Outputs,       // outputs(), once the block's feedthrough inputs are ready
  EarlyOutputs,  // outputs() before its feedthrough inputs are ready, for the outputs that read its states
  LateOutputs,   // outputs() again once they are ready, for those that read them (after its EarlyOutputs)
};
struct OrderEntry {
  size_t block = 0;
  Phase phase = Phase::Outputs;
  bool operator==(const OrderEntry&) const = default;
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
  const std::vector<CompiledBlock>& blocks() const { return blocks_; }
  const CompiledBlock& compiled(size_t b) const { return blocks_[b]; }
  const FlatBlock& block(size_t b) const { return blocks_[b].def; }
  int find_block(const std::string& name) const;  // -1 if none
  // The order in which outputs are computed: each entry a block and its Phase (the plant's EarlyOutputs and
  // LateOutputs entries around the controller that reads its q and drives its tau). With `algebraic_loops:
  // solve`, each loop's blocks are consecutive in it (AlgebraicLoop::position).
  const std::vector<OrderEntry>& order() const { return order_; }
  // The enabled and triggered subsystems, parents before their children; empty for most diagrams.
  const std::vector<ExecGroup>& groups() const { return groups_; }
  const std::vector<AlgebraicLoop>& loops() const { return loops_; }
  OutputRef source(size_t b, size_t input) const { return blocks_[b].sources[input]; }
  int input_width(size_t b, size_t i) const { return blocks_[b].in_w[i]; }
  int output_width(size_t b, size_t o) const { return blocks_[b].out_w[o]; }
  const std::vector<int>& input_widths(size_t b) const { return blocks_[b].in_w; }
  const std::vector<int>& output_widths(size_t b) const { return blocks_[b].out_w; }
  const std::vector<std::string>& input_names(size_t b) const { return blocks_[b].in_names; }
  const std::vector<std::string>& output_names(size_t b) const { return blocks_[b].out_names; }
  size_t num_signals() const { return num_signals_; }  // doubles in a Context's signal buffer
  const std::vector<std::string>& warnings() const { return warnings_; }
  const ParameterSet& base_parameters() const { return base_; }
  // Diagram parameters of the top scope with their values in this compile.
  std::vector<std::pair<std::string, Value>> top_parameters() const;

  // Builds the block instances of one run: the compiled parameters with `extra` applied on top. With `extra`
  // given, checks that widths are unchanged (a parameter that reshapes a block needs a recompile: --set does
  // that, PSO cannot).
  // `timing`, when given, receives each block's sample time in this run (sample_time may use parameters).
  std::vector<std::unique_ptr<Block>> instantiate(const ParameterSet& extra = {},
                                                  std::vector<BlockTiming>* timing = nullptr) const;

  // Checks that every target of `set` names a parameter of this diagram (with "did you mean").
  void check_targets(const ParameterSet& set) const;

 private:
  friend class DiagramCompiler;
  std::vector<ScopeValues> evaluate_scopes(const ParameterSet& set) const;
  // The block instances of these parameter values, and (in `params`) the Params each was built from, for
  // its finalize(), and (in `timing`) each block's evaluated sample time.
  std::vector<std::unique_ptr<Block>> build_blocks(const ParameterSet& set, std::vector<Params>& params,
                                                   std::vector<BlockTiming>& timing) const;

  std::string name_, file_;
  SolverSpec solver_;
  std::vector<ParamScope> scopes_;
  std::vector<CompiledBlock> blocks_;
  std::vector<OrderEntry> order_;
  std::vector<ExecGroup> groups_;
  bool solve_loops_ = false;
  std::vector<AlgebraicLoop> loops_;
  size_t num_signals_ = 0;
  std::vector<std::string> warnings_;
  ParameterSet base_;
  mutable ResourceCache cache_;  // files loaded by blocks; thread-safe, shared by all runs
};

}  // namespace blocksim
