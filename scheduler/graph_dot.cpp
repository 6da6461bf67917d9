#include "scheduler/graph_dot.hpp"

#include <map>
#include <sstream>

namespace blocksim {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

// Nested clusters from the block names' prefixes ("plant/dyn" lives in cluster "plant").
struct Cluster {
  std::map<std::string, Cluster> children;
  std::vector<size_t> blocks;
};

void emit(std::ostringstream& os, const Diagram& d, const Cluster& c, const std::string& path, int depth) {
  const std::string indent(static_cast<size_t>(2 * depth + 2), ' ');
  for (size_t b : c.blocks) {
    const FlatBlock& fb = d.block(b);
    const std::string shortname =
        fb.name.substr(fb.name.rfind('/') == std::string::npos ? 0 : fb.name.rfind('/') + 1);
    std::string label = shortname + "\\n" + fb.info->type;
    if (fb.sample_time) label += "\\nTs=" + std::to_string(fb.sample_time->period);
    os << indent << "\"" << escape(fb.name) << "\" [label=\"" << escape(label) << "\""
       << (fb.info->kind == "sources" ? ", shape=box, style=\"rounded,filled\", fillcolor=\"#e8f0fe\"" : "")
       << (fb.info->kind == "sinks" ? ", shape=box, style=\"rounded,filled\", fillcolor=\"#fdf2e0\"" : "")
       << (fb.info->kind == "control" ? ", style=filled, fillcolor=\"#e6f4ea\"" : "")
       << (fb.info->kind == "robot" ? ", style=filled, fillcolor=\"#fce8e6\"" : "") << "];\n";
  }
  for (const auto& [name, child] : c.children) {
    const std::string p = path + name + "/";
    os << indent << "subgraph \"cluster_" << escape(p) << "\" {\n"
       << indent << "  label=\"" << escape(name) << " (subsystem)\"; style=dashed; color=\"#888888\";\n";
    emit(os, d, child, p, depth + 1);
    os << indent << "}\n";
  }
}

}  // namespace

std::string to_dot(const Diagram& d) {
  std::ostringstream os;
  os << "digraph \"" << escape(d.name()) << "\" {\n"
     << "  rankdir=LR; node [shape=box, fontname=\"Helvetica\", fontsize=11]; edge [fontname=\"Helvetica\", "
        "fontsize=9];\n"
     << "  labelloc=t; label=\"" << escape(d.name()) << "\";\n";
  Cluster root;
  for (size_t b = 0; b < d.blocks().size(); ++b) {
    Cluster* c = &root;
    const std::string& name = d.block(b).name;
    size_t start = 0;
    for (size_t slash = name.find('/'); slash != std::string::npos; slash = name.find('/', start)) {
      c = &c->children[name.substr(start, slash - start)];
      start = slash + 1;
    }
    c->blocks.push_back(b);
  }
  emit(os, d, root, "", 0);
  for (size_t b = 0; b < d.blocks().size(); ++b) {
    for (size_t i = 0; i < d.input_names(b).size(); ++i) {
      const OutputRef s = d.source(b, i);
      if (!s.valid()) continue;
      const std::string& from_port = d.output_names(s.block)[s.port];
      const std::string& to_port = d.input_names(b)[i];
      std::string label = from_port + "→" + to_port + " [" + std::to_string(d.input_width(b, i)) + "]";
      os << "  \"" << escape(d.block(s.block).name) << "\" -> \"" << escape(d.block(b).name) << "\" [label=\""
         << escape(label) << "\"];\n";
    }
  }
  os << "}\n";
  return os.str();
}

}  // namespace blocksim
