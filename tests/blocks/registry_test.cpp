// Every registered block type, built from its BlockInfo::example: the ports its BlockInfo documents are the
// ports the block declares (names and order; a documented fixed width is the declared one). The list of
// types is the registry's own, so a new block is covered the moment it is registered.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "blocks/framework/registry.hpp"
#include "scheduler/param_eval.hpp"
#include "util/input_error.hpp"

namespace blocksim {
namespace {

// "u1…un" -> "u" (a pattern of numbered ports), "" for a plain name.
std::string pattern_stem(const std::string& doc_name) {
  const std::string ellipsis = "…";
  const auto dots = doc_name.find(ellipsis);
  if (dots == std::string::npos || dots < 2 || doc_name[dots - 1] != '1') return "";
  const std::string stem = doc_name.substr(0, dots - 1);
  return doc_name.substr(dots + ellipsis.size()) == stem + "n" ? stem : "";
}

bool is_whole_number(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// "" when the declared ports are the documented ones, else what differs. `declared` holds name and width.
std::string compare_ports(const std::string& dir, const std::vector<PortDoc>& docs,
                          const std::vector<std::pair<std::string, int>>& declared) {
  size_t k = 0;  // next declared port
  for (const PortDoc& d : docs) {
    const std::string stem = pattern_stem(d.name);
    if (!stem.empty()) {
      const size_t first = k;
      while (k < declared.size() && declared[k].first == stem + std::to_string(k - first + 1)) ++k;
      if (k == first) {
        return dir + " '" + d.name + "' is documented but the block declares " +
               (first < declared.size() ? "'" + declared[first].first + "'" : std::string("nothing")) +
               " there";
      }
      continue;
    }
    if (d.name.find("…") != std::string::npos) return dir + " '" + d.name + "' is not a pattern stem1…stemn";
    if (k >= declared.size()) return dir + " '" + d.name + "' is documented but not declared";
    if (declared[k].first != d.name) {
      return dir + " '" + d.name + "' is documented where the block declares '" + declared[k].first + "'";
    }
    if (is_whole_number(d.width) && declared[k].second != kInherit &&
        std::stoi(d.width) != declared[k].second) {
      return dir + " '" + d.name + "' is documented " + d.width + " wide but declared " +
             std::to_string(declared[k].second) + " wide";
    }
    ++k;
  }
  if (k < declared.size()) return dir + " '" + declared[k].first + "' is declared but not documented";
  return "";
}

std::vector<std::pair<std::string, int>> input_names(const Block& b) {
  std::vector<std::pair<std::string, int>> out;
  for (const auto& p : b.inputs()) out.emplace_back(p.name, p.width);
  return out;
}

std::vector<std::pair<std::string, int>> output_names(const Block& b) {
  std::vector<std::pair<std::string, int>> out;
  for (const auto& p : b.outputs_decl()) out.emplace_back(p.name, p.width);
  return out;
}

TEST(Registry, EveryTypeDeclaresThePortsItDocuments) {
  const Registry& r = builtin_registry();
  ASSERT_GT(r.all().size(), 30u);
  // Robot names (model: puma560) are looked up from a diagram under diagrams/, as a user's would be.
  const std::string dir = std::string(BLOCKSIM_SOURCE_DIR) + "/diagrams";
  for (const auto& [type, info] : r.all()) {
    SCOPED_TRACE("block type " + type + ", example " + info.example);
    ASSERT_FALSE(info.example.empty()) << "give BlockInfo::example";
    ASSERT_TRUE(info.make) << "no factory";
    std::unique_ptr<Block> block;
    try {
      block = info.make(params_from_yaml(info, info.example, "example", dir));
    } catch (const InputError& e) {
      FAIL() << "the example does not build: " << e.formatted();
    }
    EXPECT_EQ(compare_ports("input", info.inputs, input_names(*block)), "");
    EXPECT_EQ(compare_ports("output", info.outputs, output_names(*block)), "");
  }
}

TEST(Registry, StructureTypesAreNoBlocks) {
  for (const std::string& type : builtin_registry().structure_types()) {
    EXPECT_FALSE(builtin_registry().find_structure(type)->make) << type;
    EXPECT_EQ(builtin_registry().find(type), nullptr) << type;
  }
}

// The check itself: it sees a missing, an extra, a renamed and a reordered port, and reads patterns.
TEST(Registry, PortComparisonFindsEveryMismatch) {
  using Ports = std::vector<std::pair<std::string, int>>;
  const std::vector<PortDoc> u = {{"u", "inherited", ""}};
  EXPECT_EQ(compare_ports("input", u, Ports{{"u", 0}}), "");
  EXPECT_NE(compare_ports("input", u, Ports{}), "");
  EXPECT_NE(compare_ports("input", u, Ports{{"u", 0}, {"v", 0}}), "");
  EXPECT_NE(compare_ports("input", u, Ports{{"x", 0}}), "");
  const std::vector<PortDoc> q_qd = {{"q", "n", ""}, {"qd", "n", ""}};
  EXPECT_NE(compare_ports("input", q_qd, Ports{{"qd", 3}, {"q", 3}}), "");
  const std::vector<PortDoc> numbered = {{"u1…un", "inherited", ""}};
  EXPECT_EQ(compare_ports("input", numbered, Ports{{"u1", 0}, {"u2", 0}, {"u3", 0}}), "");
  EXPECT_EQ(compare_ports("input", numbered, Ports{{"u1", 0}}), "");
  EXPECT_NE(compare_ports("input", numbered, Ports{{"u", 0}}), "");
  EXPECT_NE(compare_ports("input", numbered, Ports{{"u1", 0}, {"u3", 0}}), "");
  EXPECT_NE(compare_ports("input", {{"u1…uk", "", ""}}, Ports{{"u1", 0}}), "");
  const std::vector<PortDoc> fixed = {{"p", "3", ""}};
  EXPECT_EQ(compare_ports("output", fixed, Ports{{"p", 3}}), "");
  EXPECT_NE(compare_ports("output", fixed, Ports{{"p", 4}}), "");
}

}  // namespace
}  // namespace blocksim
