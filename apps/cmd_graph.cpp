// blocksim graph DIAGRAM [-o FILE.dot|.svg|.png]: the diagram as Graphviz DOT, or rendered through `dot`.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "scheduler/graph_dot.hpp"

namespace blocksim::apps {

namespace fs = std::filesystem;

void add_graph_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("graph", "Draw a diagram (Graphviz DOT; SVG or PNG through dot)");
  auto args = std::make_shared<DiagramArgs>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("diagram", args->path, "Diagram file (YAML)")->required();
  cmd->add_option("-o,--output", *out, "FILE.dot, FILE.svg or FILE.png (default: DOT on stdout)");
  cmd->add_option("--set", args->sets, "Override a parameter: NAME=VALUE or BLOCK.PARAM=VALUE");
  cmd->callback([=, &status] {
    status = guarded([&] {
      auto d = Diagram::load(args->path, overrides_of(*args));
      const std::string dot = to_dot(*d);
      if (out->empty()) {
        std::cout << dot;
        return 0;
      }
      const std::string ext = fs::path(*out).extension().string();
      if (ext != ".dot" && ext != ".svg" && ext != ".png") {
        throw InputError({"<command line>", 0, 0}, "graph output must end in .dot, .svg or .png, not '" + ext + "'");
      }
      if (fs::path(*out).has_parent_path()) fs::create_directories(fs::path(*out).parent_path());
      const std::string dot_path = ext == ".dot" ? *out : *out + ".dot.tmp";
      {
        std::ofstream f(dot_path);
        f << dot;
        if (!f) throw std::runtime_error("cannot write '" + dot_path + "'");
      }
      if (ext == ".dot") return 0;
      if (std::system("command -v dot >/dev/null 2>&1") != 0) {
        fs::remove(dot_path);
        std::cerr << "error: rendering " << ext << " needs Graphviz's `dot` (Debian package graphviz); "
                  << "write a .dot file instead\n";
        return 1;
      }
      const std::string command = "dot -T" + ext.substr(1) + " -o '" + *out + "' '" + dot_path + "'";
      const int rc = std::system(command.c_str());
      fs::remove(dot_path);
      if (rc != 0) {
        std::cerr << "error: dot failed to render " << *out << "\n";
        return 1;
      }
      return 0;
    });
  });
}

}  // namespace blocksim::apps
