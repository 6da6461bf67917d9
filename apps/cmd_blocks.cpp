// blocksim blocks [TYPE]: the block catalogue, printed from the registry (so it cannot drift from the code).
// The ports are those of a block built from the type's example, with the docs its constructor gives them.
#include <filesystem>
#include <iostream>
#include <map>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "blocks/framework/port_lines.hpp"
#include "blocks/framework/registry.hpp"
#include "scheduler/param_eval.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

namespace {

std::string range_of(const ParamSpec& p) {
  const bool lo = p.lower > -1e299, hi = p.upper < 1e299;
  if (!lo && !hi) return "";
  return " in [" + (lo ? format_number(p.lower) : std::string("-inf")) + ", " +
         (hi ? format_number(p.upper) : std::string("inf")) + "]";
}

void print_ports(const char* title, const std::vector<PortLine>& lines) {
  std::cout << "  " << title << ":" << (lines.empty() ? " none" : "") << "\n";
  for (const auto& p : lines) std::cout << "    " << p.name << " [" << p.width << "]  " << p.what << "\n";
}

// Files named in examples (model: puma560, a from_file's CSV) are looked up as from a diagram in diagrams/
// of the source tree of build/bin/blocksim, as tests/blocks/registry_test.cpp builds them, so the catalogue
// does not depend on the current directory.
std::string example_dir() {
  const std::filesystem::path diagrams = std::filesystem::path(exe_dir()) / ".." / ".." / "diagrams";
  std::error_code ec;
  return std::filesystem::is_directory(diagrams / "robots", ec) ? diagrams.string() : ".";
}

void print_one(const BlockInfo& info, bool with_example) {
  std::cout << info.type << " (" << info.kind << ")\n  " << one_paragraph(info.doc) << "\n";
  std::cout << "  sample time: " << to_string(info.sample_time) << "\n";
  try {
    const auto block = info.make(params_from_yaml(info, info.example, "example", example_dir()));
    print_ports("inputs", port_lines(block->input_ports()));
    print_ports("outputs", port_lines(block->output_ports()));
    // bdf and adams assemble the Jacobian from these where every block on a path from a state to a
    // derivative gives them (README, "Solvers").
    const char* partials = block->input_ports().empty()    ? "none needed (no inputs)"
                           : block->output_ports().empty() ? "none needed (no outputs)"
                           : block->provides_partials()    ? "yes"
                                                           : "no (bdf, adams: difference quotients)";
    std::cout << "  jacobian partials: " << partials << "\n";
  } catch (const InputError& e) {
    // A program moved out of its source tree, run elsewhere, finds no robot file for the example: the
    // catalogue still lists everything else and says why the ports are missing.
    std::cout << "  ports: not listed, the example does not build here (" << e.what() << ")\n";
  }
  std::cout << "  parameters:" << (info.params.empty() ? " none" : "") << "\n";
  for (const auto& p : info.params) {
    std::cout << "    " << p.name << " (" << to_string(p.type) << range_of(p) << ")";
    if (p.required)
      std::cout << " required";
    else if (!p.default_yaml.empty())
      std::cout << " default " << p.default_yaml;
    else
      std::cout << " optional";
    std::cout << "  " << p.doc << "\n";
  }
  if (with_example && !info.example.empty()) std::cout << "  example: " << info.example << "\n";
}

// The types the flattener resolves rather than the registry (scheduler/flatten.cpp): they build no block of
// their own. One table for the list and for `blocksim blocks TYPE`.
struct StructureType {
  const char* type;
  const char* doc;
  std::vector<std::pair<const char*, const char*>> params;
};

const std::vector<StructureType>& structure_types() {
  static const std::vector<StructureType> types = {
      {"subsystem",
       "Includes another diagram file in place: its blocks are named NAME/block, its inport and outport "
       "blocks become this block's ports (named as those blocks), and it is flattened before compiling, so a "
       "loop through it is judged on the real signal path. With enable and/or trigger it is an enabled or "
       "triggered subsystem (README, \"Enabled and triggered subsystems\").",
       {{"file", "the diagram file (YAML), relative to this file (required)"},
        {"parameters",
         "map NAME: VALUE of the included diagram's parameters (they may use this diagram's $names)"},
        {"enable", "true: adds a scalar input 'enable'; the subsystem runs while it is > 0 (default false)"},
        {"trigger", "rising | falling | either: adds an input 'trigger'; the subsystem runs at its edges"},
        {"while_disabled", "held | reset: the outputs while disabled (default held; with enable: true)"},
        {"on_enable", "held | reset: the states when enabled again (default held; with enable: true)"}}},
      {"inport",
       "An input port of the diagram it is in, which makes that diagram a subsystem: its output is what the "
       "including diagram wires to the port named as this block.",
       {{"index", "the port's place among the inports (default: file order, after the indexed ones)"}}},
      {"outport",
       "An output port of the diagram it is in: its input is what the including diagram reads from the port "
       "named as this block.",
       {{"index", "the port's place among the outports (default: file order, after the indexed ones)"}}},
  };
  return types;
}

const StructureType* find_structure_type(const std::string& type) {
  for (const auto& t : structure_types()) {
    if (t.type == type) return &t;
  }
  return nullptr;
}

void print_structure_type(const StructureType& t, bool full) {
  std::cout << t.type << " (structure)\n  " << t.doc << "\n  parameters:\n";
  for (const auto& [name, doc] : t.params) std::cout << "    " << name << "  " << doc << "\n";
  if (full && std::string(t.type) == "subsystem")
    std::cout
        << "  example: {name: plant, type: subsystem, params: {file: plant.yaml, parameters: {m: 2}}}\n";
}

}  // namespace

void add_blocks_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("blocks", "List the block types, or describe one");
  auto type = std::make_shared<std::string>();
  cmd->add_option("type", *type, "A block type");
  cmd->callback([=, &status] {
    status = guarded([&] {
      const Registry& r = builtin_registry();
      if (!type->empty()) {
        const BlockInfo* info = r.find(*type);
        if (const StructureType* st = info ? nullptr : find_structure_type(*type)) {
          print_structure_type(*st, /*full=*/true);
          return 0;
        }
        if (!info) {
          InputError err({"<command line>", 0, 0}, "unknown block type '" + *type + "'");
          std::vector<std::string> known = r.types();
          for (const auto& t : structure_types()) known.emplace_back(t.type);
          const std::string guess = closest_match(*type, known);
          if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
          throw err;
        }
        print_one(*info, /*with_example=*/true);
        return 0;
      }
      std::map<std::string, std::vector<const BlockInfo*>> by_kind;
      for (const auto& [name, info] : r.all()) by_kind[info.kind].push_back(&info);
      for (const auto& [kind, infos] : by_kind) {
        std::cout << "== " << kind << " ==\n";
        for (const BlockInfo* info : infos) {
          print_one(*info, /*with_example=*/false);
          std::cout << "\n";
        }
      }
      std::cout << "== structure ==\n";
      for (const auto& t : structure_types()) {
        print_structure_type(t, /*full=*/false);
        std::cout << "\n";
      }
      return 0;
    });
  });
}

}  // namespace blocksim::apps
