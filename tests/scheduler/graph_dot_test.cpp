// The DOT drawing of a diagram (`blocksim graph`, the study's Figures 2-4): one box per block with one slot
// per declared port, edges from slot to slot, loops laid out backwards, subsystems as clusters, and a text
// that Graphviz renders without a warning.
#include "scheduler/graph_dot.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/run_blocksim.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

std::string source(const std::string& rel) {
  return std::string(BLOCKSIM_SOURCE_DIR) + "/" + rel;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// The label of the node statement of `name`: the text between `"name" [label=<` and `>];`, or "" when the
// node is missing.
std::string node_label(const std::string& dot, const std::string& name) {
  const std::string start = "\"" + name + "\" [label=<";
  const size_t at = dot.find(start);
  if (at == std::string::npos) return "";
  const size_t end = dot.find(">];\n", at);
  return dot.substr(at + start.size(), end - at - start.size());
}

const std::vector<std::string> kDiagrams = {"diagrams/examples/mass_spring_damper.yaml",
                                            "diagrams/examples/multirate_pi.yaml",
                                            "diagrams/puma560/pid.yaml",
                                            "diagrams/puma560/smc.yaml",
                                            "diagrams/puma560/ismc.yaml",
                                            "diagrams/puma560/plant_open_loop.yaml",
                                            "diagrams/puma560/real_arm/ismc.yaml",
                                            "diagrams/puma560/real_arm/open_loop.yaml"};

TEST(GraphDot, OneBoxPerBlockWithOneSlotPerDeclaredPort) {
  for (const auto& file : kDiagrams) {
    SCOPED_TRACE(file);
    const auto d = Diagram::load(source(file));
    const std::string dot = to_dot(*d);
    // A newline escaped for a quoted label ("\n") is printed literally inside an HTML-like label.
    EXPECT_EQ(dot.find("\\n"), std::string::npos);
    EXPECT_EQ(count(dot, " [label=<"), d->blocks().size());
    for (size_t b = 0; b < d->blocks().size(); ++b) {
      const std::string& name = d->block(b).name;
      const std::string label = node_label(dot, name);
      ASSERT_FALSE(label.empty()) << name;
      EXPECT_EQ(count(dot, "\"" + name + "\" [label=<"), 1u) << name;
      EXPECT_EQ(count(label, " PORT=\"i"), d->input_names(b).size()) << name;
      EXPECT_EQ(count(label, " PORT=\"o"), d->output_names(b).size()) << name;
      for (size_t i = 0; i < d->input_names(b).size(); ++i)
        EXPECT_NE(label.find(" PORT=\"i" + std::to_string(i) + "\""), std::string::npos) << name << " i" << i;
      for (size_t o = 0; o < d->output_names(b).size(); ++o)
        EXPECT_NE(label.find(" PORT=\"o" + std::to_string(o) + "\""), std::string::npos) << name << " o" << o;
      // Titled with its own name (the part after the subsystem path) and its type.
      const std::string shortname =
          name.substr(name.rfind('/') == std::string::npos ? 0 : name.rfind('/') + 1);
      EXPECT_NE(label.find("<B>" + shortname + "</B>"), std::string::npos) << name;
      EXPECT_NE(label.find(d->block(b).info->type), std::string::npos) << name;
    }
    // One edge per wired input, from its source's output slot, labelled with its width only when that is > 1.
    size_t wired = 0;
    for (size_t b = 0; b < d->blocks().size(); ++b)
      for (size_t i = 0; i < d->input_names(b).size(); ++i) {
        const OutputRef s = d->source(b, i);
        if (!s.valid()) continue;
        ++wired;
        const std::string from = "\"" + d->block(s.block).name + "\":o" + std::to_string(s.port) + ":e";
        const std::string to = "\"" + d->block(b).name + "\":i" + std::to_string(i) + ":w";
        size_t at = dot.find("  " + from + " -> " + to);
        if (at == std::string::npos) at = dot.find("  " + to + " -> " + from);  // a loop's return path
        ASSERT_NE(at, std::string::npos) << from << " -> " << to;
        const std::string line = dot.substr(at, dot.find('\n', at) - at);
        const int w = d->input_width(b, i);
        EXPECT_EQ(line.find("label=") != std::string::npos, w > 1) << line;
        if (w > 1) {
          EXPECT_NE(line.find("label=\"" + std::to_string(w) + "\""), std::string::npos) << line;
        }
      }
    EXPECT_EQ(count(dot, " -> "), wired);
  }
}

// mass_spring_damper: force -> net -> accel -> vel -> pos, with the damper (vel -> damp -> net.u2) and the
// spring (pos -> spring -> net.u3) closing loops. Walking from the source `force`, those two signals into
// `net` are the ones that return, so they are written target first with dir=back; the rest run forward.
TEST(GraphDot, LoopsAreLaidOutBackwards) {
  const std::string dot = to_dot(*Diagram::load(source("diagrams/examples/mass_spring_damper.yaml")));
  EXPECT_NE(dot.find("  \"net\":i1:w -> \"damp\":o0:e [dir=back];\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("  \"net\":i2:w -> \"spring\":o0:e [dir=back];\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("  \"force\":o0:e -> \"net\":i0:w;\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("  \"vel\":o0:e -> \"pos\":i0:w;\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("  \"pos\":o0:e -> \"spring\":i0:w;\n"), std::string::npos) << dot;
  EXPECT_EQ(count(dot, "dir=back"), 2u) << dot;
  EXPECT_NE(dot.find("rankdir=LR"), std::string::npos);
  // The scope, a sink of the top level, stands in the last column.
  EXPECT_NE(dot.find("{ rank=max; \"scope\"; }"), std::string::npos) << dot;
}

TEST(GraphDot, SubsystemsAreLabelledClustersAndKindsAreColoured) {
  const std::string dot = to_dot(*Diagram::load(source("diagrams/puma560/ismc.yaml")));
  EXPECT_NE(dot.find("subgraph \"cluster_plant/\" {\n"), std::string::npos) << dot;
  EXPECT_NE(dot.find("label=\"plant (subsystem)\""), std::string::npos) << dot;
  const std::string arm = node_label(dot, "plant/arm");
  EXPECT_NE(arm.find("BGCOLOR=\"#fce8e6\""), std::string::npos) << arm;               // robot
  EXPECT_NE(node_label(dot, "ctrl").find("BGCOLOR=\"#e6f4ea\""), std::string::npos);  // control
  EXPECT_NE(node_label(dot, "ref").find("BGCOLOR=\"#e8f0fe\""), std::string::npos);   // source
  // A sampled block shows its period.
  const std::string sampled = to_dot(*Diagram::load(source("diagrams/puma560/real_arm/ismc.yaml")));
  EXPECT_NE(node_label(sampled, "ctrl").find("ismc, Ts=0.001"), std::string::npos)
      << node_label(sampled, "ctrl");
}

// Graphviz draws every diagram without a word on stderr: no HTML-label syntax error, no unknown port, no
// font or layout warning.
TEST(GraphDot, RendersThroughDotWithoutWarnings) {
  if (!testing::have_command("dot")) GTEST_SKIP() << "graphviz not installed";
  const testing::TempDir dir;
  for (const auto& file : kDiagrams) {
    SCOPED_TRACE(file);
    const std::string dot_file = dir.write("g.dot", to_dot(*Diagram::load(source(file))));
    for (const char* format : {"svg", "png"}) {
      const std::string out = dir.file(std::string("g.") + format);
      const testing::ProcessResult r = testing::run_program(
          "/bin/sh", {"-c", std::string("exec dot -T") + format + " -o '" + out + "' '" + dot_file + "'"});
      EXPECT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(r.err, "") << format;
      EXPECT_GT(testing::read_file(out).size(), 100u) << format;
    }
  }
}

}  // namespace
}  // namespace blocksim
