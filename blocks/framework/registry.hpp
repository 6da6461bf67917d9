#pragma once
// Maps the type names used in YAML to factories and parameter schemas. `blocksim blocks` prints it, so the
// catalogue cannot drift from the code.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "blocks/framework/block.hpp"
#include "blocks/framework/params.hpp"

namespace blocksim {

// The sample time of a block type, as `blocksim blocks` prints it (to_string). The compiler requires a
// block-level sample_time of every block of a Discrete type.
enum class SampleTime {
  Inherited,             // "inherited": computed whenever it is evaluated, discrete if given a sample_time
  Continuous,            // "continuous"
  ContinuousOrDiscrete,  // "continuous (or discrete with sample_time)"
  Discrete,              // "discrete (needs sample_time)"
  Constant,              // "constant"
  // "piecewise constant (changes only at major steps)": a continuous source whose outputs read only t_major
  // (step, pulse), Simulink's "fixed in minor step": a solver stage keeps its major-step outputs.
  PiecewiseConstant,
  LogTimes,  // "log times (solver log_dt)": a scope
};
const char* to_string(SampleTime s);

// What the engine does with a block besides running it, so that no part of it compares type names. Scopes
// get a log (and a CSV file); the structural roles never become blocks: flattening inlines subsystems and
// joins the wiring through their inports and outports. Their entries have no factory.
enum class BlockRole { Plain, Scope, Subsystem, Inport, Outport };

// A block's <name>_info() returns one as a designated initializer, `return {.type = "gain", .doc = …};`,
// naming only what it sets. Every member has a default (the `{}`s tell GCC so, which would otherwise warn
// of each one left out).
struct BlockInfo {
  std::string type{};  // YAML type name
  std::string kind{};  // sources, math, …: the folder it is registered from (Registry::add sets it)
  // One paragraph. It may be written as a raw string over several indented lines: the catalogue prints it
  // through one_paragraph (below), which folds each run of white space to one space and trims the ends.
  std::string doc{};
  std::vector<ParamSpec> params{};
  SampleTime sample_time = SampleTime::Inherited;
  // Parameters a user might write, as a YAML map ("{signs: '+-+'}"). `blocksim blocks` lists the ports
  // (and their PortDocs) of a block built from it, so it should declare every port the type can have
  // (output_s: true, say) and more than one of numbered ports, which the catalogue shows as "u1…un".
  std::string example{};
  std::function<std::unique_ptr<Block>(const Params&)> make{};  // factory<B> for a block built from Params
  // Blocks with numbered inputs u1…un whose count is a parameter `inputs` (scope): when the user leaves
  // `inputs` out, the loader sets it from the highest uN that the diagram wires.
  bool inputs_from_wiring = false;
  BlockRole role = BlockRole::Plain;
};

// A BlockInfo::doc as one line: each run of white space one space, the ends trimmed. Done where a doc is
// shown (`blocksim blocks`), not when the registry is built: every start of the program builds it, and
// only the catalogue reads the docs.
std::string one_paragraph(std::string text);

// The usual BlockInfo::make: `.make = factory<Gain>`.
template <class B>
std::unique_ptr<Block> factory(const Params& p) {
  return std::make_unique<B>(p);
}

class Registry {
 public:
  // Both refuse a type already registered, of either sort (std::logic_error): two blocks of one name would
  // leave the diagram's meaning to the registration order. builtin_registry() is built at start-up, so a
  // duplicate stops the program before it reads anything.
  void add(const std::string& kind, BlockInfo info);
  const BlockInfo* find(const std::string& type) const;
  std::vector<std::string> types() const;
  const std::map<std::string, BlockInfo>& all() const { return infos_; }

  // The structural types (subsystem, inport, outport): looked up by the flattener, not block types (find(),
  // types() and all() do not list them; `blocksim blocks` describes them apart).
  void add_structure(BlockInfo info);
  const BlockInfo* find_structure(const std::string& type) const;
  std::vector<std::string> structure_types() const;

 private:
  void refuse_duplicate(const std::string& type) const;
  std::map<std::string, BlockInfo> infos_;
  std::map<std::string, BlockInfo> structure_;
};

// Every block type of the library (blocks/register_all.cpp).
const Registry& builtin_registry();

}  // namespace blocksim
