// Every registered block type builds from its BlockInfo::example, and the ports it declares there are the
// ones the catalogue lists (port_lines): each with a doc, numbered ports shown as their pattern. The list of
// types is the registry's own, so a new block is covered the moment it is registered.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "blocks/framework/port_lines.hpp"
#include "blocks/framework/registry.hpp"
#include "scheduler/param_eval.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

// "" when every port has a doc and no numbered port stands alone (the example should show the pattern
// u1…un, so it declares at least two), else what is wrong.
template <class Port>
std::string check_ports(const std::string& dir, const std::vector<Port>& ports) {
  for (const Port& p : ports) {
    if (p.doc.what.empty()) return dir + " '" + p.name + "' has no doc";
  }
  // Fixed ports that are numbered but documented apart (a switch's u1, u2, u3) are no pattern: a port
  // stem1 is alone only when no stem2 follows it.
  auto declares = [&](const std::string& name) {
    for (const Port& p : ports) {
      if (p.name == name) return true;
    }
    return false;
  };
  for (const PortLine& line : port_lines(ports)) {
    if (line.name.size() > 1 && line.name.back() == '1' &&
        !declares(line.name.substr(0, line.name.size() - 1) + "2")) {
      return dir + " '" + line.name + "' is a numbered port alone: give the example two";
    }
  }
  return "";
}

TEST(Registry, EveryTypeBuildsFromItsExampleWithDocumentedPorts) {
  const Registry& r = builtin_registry();
  ASSERT_GT(r.all().size(), 30u);
  // Robot names (model: puma560) are looked up from a diagram under diagrams/, as a user's would be.
  const std::string dir = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams";
  for (const auto& [type, info] : r.all()) {
    SCOPED_TRACE("block type " + type + ", example " + info.example);
    ASSERT_FALSE(info.kind.empty());
    ASSERT_FALSE(info.example.empty()) << "give BlockInfo::example";
    ASSERT_TRUE(info.make) << "no factory";
    std::unique_ptr<Block> block;
    try {
      block = info.make(params_from_yaml(info, info.example, "example", dir));
    } catch (const InputError& e) {
      FAIL() << "the example does not build: " << e.formatted();
    }
    EXPECT_EQ(check_ports("input", block->input_ports()), "");
    EXPECT_EQ(check_ports("output", block->output_ports()), "");
  }
}

TEST(Registry, RefusesATypeRegisteredTwice) {
  Registry r;
  const BlockInfo gain = builtin_registry().all().at("gain");
  r.add("math", gain);
  EXPECT_THROW(r.add("math", gain), std::logic_error);
  EXPECT_THROW(r.add_structure(gain), std::logic_error);
  const BlockInfo subsystem = *builtin_registry().find_structure("subsystem");
  r.add_structure(subsystem);
  EXPECT_THROW(r.add("structure", subsystem), std::logic_error);
  EXPECT_EQ(r.types(), std::vector<std::string>{"gain"});
}

TEST(Registry, StructureTypesAreNoBlocks) {
  for (const std::string& type : builtin_registry().structure_types()) {
    EXPECT_FALSE(builtin_registry().find_structure(type)->make) << type;
    EXPECT_EQ(builtin_registry().find(type), nullptr) << type;
  }
}

std::vector<std::string> names(const std::vector<PortLine>& lines) {
  std::vector<std::string> out;
  for (const auto& l : lines) out.push_back(l.name);
  return out;
}

InputPort port(const std::string& name, int width = kInherit, const std::string& what = "signal") {
  return {name, width, {what, ""}};
}

TEST(PortLines, NumberedPortsWithOneDocAreOnePattern) {
  using Names = std::vector<std::string>;
  EXPECT_EQ(names(port_lines(std::vector{port("u1"), port("u2"), port("u3")})), Names{"u1…un"});
  EXPECT_EQ(names(port_lines(std::vector{port("x"), port("u1"), port("u2"), port("y")})),
            (Names{"x", "u1…un", "y"}));
  // Not a run u1, u2, …: one port, a gap, a name whose stem differs, or ports documented apart.
  EXPECT_EQ(names(port_lines(std::vector{port("u1")})), Names{"u1"});
  EXPECT_EQ(names(port_lines(std::vector{port("u1"), port("u3")})), (Names{"u1", "u3"}));
  EXPECT_EQ(names(port_lines(std::vector{port("u1"), port("v2")})), (Names{"u1", "v2"}));
  EXPECT_EQ(names(port_lines(std::vector{port("u1"), port("u2", kInherit, "other")})), (Names{"u1", "u2"}));
  EXPECT_EQ(names(port_lines(std::vector{port("u1", 2), port("u2", 3)})), (Names{"u1", "u2"}));
}

TEST(PortLines, WidthIsTheDocOrTheDeclaredOne) {
  const std::vector<InputPort> ports = {port("u"), port("p", 3), {"q", 3, {"angles", "n"}}};
  const auto lines = port_lines(ports);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].width, "inherited");
  EXPECT_EQ(lines[1].width, "3");
  EXPECT_EQ(lines[2].width, "n");
  EXPECT_EQ(lines[2].what, "angles");
}

}  // namespace
}  // namespace blocksim
