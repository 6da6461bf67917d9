#include "scheduler/graph_dot.hpp"

#include <map>
#include <sstream>
#include <vector>

#include "util/number_format.hpp"
#include "util/quoted.hpp"

namespace blocksim {

namespace {

// Text inside an HTML-like label: markup characters as entities.
std::string html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The colour of a block's title by kind, as the legend of the README describes ("" = white).
const char* kind_colour(const std::string& kind) {
  if (kind == "sources") return "#e8f0fe";
  if (kind == "sinks") return "#fdf2e0";
  if (kind == "control") return "#e6f4ea";
  if (kind == "robot") return "#fce8e6";
  return "#ffffff";
}

// One column of port slots (inputs on the left, outputs on the right); ports are named i<k> / o<k>.
std::string port_column(const std::vector<std::string>& names, char prefix, const char* align) {
  std::string s = "<TD><TABLE BORDER=\"0\" CELLBORDER=\"1\" CELLSPACING=\"0\" CELLPADDING=\"2\">";
  for (size_t k = 0; k < names.size(); ++k)
    s += "<TR><TD PORT=\"" + std::string(1, prefix) + std::to_string(k) + "\" ALIGN=\"" + align +
         "\" BGCOLOR=\"#ffffff\"><FONT POINT-SIZE=\"9\">" + html(names[k]) + "</FONT></TD></TR>";
  return s + "</TABLE></TD>";
}

std::string block_label(const Diagram& d, size_t b) {
  const FlatBlock& fb = d.block(b);
  const size_t slash = fb.name.rfind('/');
  const std::string shortname = slash == std::string::npos ? fb.name : fb.name.substr(slash + 1);
  std::string title = "<B>" + html(shortname) + "</B><BR/><FONT POINT-SIZE=\"9\">" + html(fb.info->type);
  if (fb.sample_time) title += ", Ts=" + html(format_number(fb.sample_time->period));
  title += "</FONT>";
  std::string s =
      "<<TABLE BORDER=\"1\" CELLBORDER=\"0\" CELLSPACING=\"0\" CELLPADDING=\"3\" COLOR=\"#555555\" "
      "BGCOLOR=\"" +
      std::string(kind_colour(fb.info->kind)) + "\"><TR>";
  if (!d.input_names(b).empty()) s += port_column(d.input_names(b), 'i', "LEFT");
  s += "<TD>" + title + "</TD>";
  if (!d.output_names(b).empty()) s += port_column(d.output_names(b), 'o', "RIGHT");
  return s + "</TR></TABLE>>";
}

// Nested clusters from the block names' prefixes ("plant/dyn" lives in cluster "plant").
struct Cluster {
  std::map<std::string, Cluster> children;
  std::vector<size_t> blocks;
};

void emit(std::ostringstream& os, const Diagram& d, const Cluster& c, const std::string& path, int depth) {
  const std::string indent(static_cast<size_t>(2 * depth + 2), ' ');
  for (size_t b : c.blocks)
    os << indent << quoted(d.block(b).name) << " [label=" << block_label(d, b) << "];\n";
  for (const auto& [name, child] : c.children) {
    const std::string p = path + name + "/";
    os << indent << "subgraph " << quoted("cluster_" + p) << " {\n"
       << indent << "  label=" << quoted(name + " (subsystem)")
       << "; style=\"dashed,rounded\"; color=\"#888888\"; fontsize=10;\n";
    emit(os, d, child, p, depth + 1);
    os << indent << "}\n";
  }
}

// The signals that close a loop: the back edges of a depth-first walk that starts from the blocks without
// wired inputs (the sources) in file order, so the forward path of a control loop runs left to right and
// the measured output is the edge routed back. back[b][i] marks input i of block b.
std::vector<std::vector<bool>> back_edges(const Diagram& d) {
  const size_t n = d.blocks().size();
  std::vector<std::vector<std::pair<size_t, size_t>>> out(n);  // block -> (target block, its input)
  std::vector<bool> has_input(n, false);
  std::vector<std::vector<bool>> back(n);
  for (size_t b = 0; b < n; ++b) {
    back[b].assign(d.input_names(b).size(), false);
    for (size_t i = 0; i < d.input_names(b).size(); ++i) {
      const OutputRef s = d.source(b, i);
      if (!s.valid()) continue;
      out[s.block].emplace_back(b, i);
      has_input[b] = true;
    }
  }
  enum Mark { White, Grey, Black };
  std::vector<Mark> mark(n, White);
  const auto walk = [&](size_t root) {
    std::vector<std::pair<size_t, size_t>> stack{{root, 0}};  // block, next out-edge
    mark[root] = Grey;
    while (!stack.empty()) {
      auto& [b, next] = stack.back();
      if (next == out[b].size()) {
        mark[b] = Black;
        stack.pop_back();
        continue;
      }
      const auto [to, input] = out[b][next++];
      if (mark[to] == Grey) {
        back[to][input] = true;
      } else if (mark[to] == White) {
        mark[to] = Grey;
        stack.emplace_back(to, 0);
      }
    }
  };
  for (size_t b = 0; b < n; ++b)
    if (!has_input[b] && mark[b] == White) walk(b);
  for (size_t b = 0; b < n; ++b)
    if (mark[b] == White) walk(b);
  return back;
}

}  // namespace

std::string to_dot(const Diagram& d) {
  std::ostringstream os;
  os << "digraph " << quoted(d.name()) << " {\n"
     << "  rankdir=LR; newrank=true; nodesep=0.35; ranksep=0.55; fontname=\"Helvetica\"; fontsize=12;\n"
     << "  node [shape=none, margin=0, fontname=\"Helvetica\", fontsize=11];\n"
     << "  edge [fontname=\"Helvetica\", fontsize=9, arrowsize=0.7, color=\"#333333\"];\n"
     << "  labelloc=t; label=" << quoted(d.name()) << ";\n";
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
  // Scopes and other sinks of the top level in the last column, where a Simulink diagram has its scopes.
  std::string sinks;
  for (size_t b : root.blocks)
    if (d.block(b).info->kind == "sinks") sinks += " " + quoted(d.block(b).name) + ";";
  if (!sinks.empty()) os << "  { rank=max;" << sinks << " }\n";
  const auto back = back_edges(d);
  for (size_t b = 0; b < d.blocks().size(); ++b) {
    for (size_t i = 0; i < d.input_names(b).size(); ++i) {
      const OutputRef s = d.source(b, i);
      if (!s.valid()) continue;
      const std::string from = quoted(d.block(s.block).name) + ":o" + std::to_string(s.port) + ":e";
      const std::string to = quoted(d.block(b).name) + ":i" + std::to_string(i) + ":w";
      std::string attrs;
      if (d.input_width(b, i) > 1) attrs += "label=\"" + std::to_string(d.input_width(b, i)) + "\"";
      // Laid out from the target to the source, drawn with the arrow at the target: the loop's return path.
      if (back[b][i]) attrs += std::string(attrs.empty() ? "" : ", ") + "dir=back";
      os << "  " << (back[b][i] ? to + " -> " + from : from + " -> " + to);
      if (!attrs.empty()) os << " [" << attrs << "]";
      os << ";\n";
    }
  }
  os << "}\n";
  return os.str();
}

}  // namespace blocksim
