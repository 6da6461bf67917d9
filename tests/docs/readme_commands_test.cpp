// The README's command table against the program: every option that `blocksim COMMAND --help` lists is in
// that command's row, and every command has a row.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_blocksim.hpp"

namespace blocksim {
namespace {

// The rows of the table under "## Commands", by the command they begin with ("| `blocksim run …").
std::string command_row(const std::string& readme, const std::string& command) {
  const size_t table = readme.find("## Commands");
  if (table == std::string::npos) return "";
  std::istringstream lines(readme.substr(table));
  const std::string start = "| `blocksim " + command + " ";
  for (std::string l; std::getline(lines, l);) {
    if (l.rfind("## ", 0) == 0 && l != "## Commands") break;
    if (l.rfind(start, 0) == 0) return l;
  }
  return "";
}

// The long options (--name) and short ones (-x) of a command's --help, --help itself left out.
std::vector<std::string> options_of(const std::string& help) {
  std::vector<std::string> out;
  const size_t at = help.find("Options:");
  std::istringstream lines(help.substr(at == std::string::npos ? 0 : at));
  const std::regex option(R"(^\s+((-[A-Za-z]),)?(--[a-z][a-z-]*))");
  for (std::string l; std::getline(lines, l);) {
    std::smatch m;
    if (!std::regex_search(l, m, option) || m[3] == "--help") continue;
    if (m[2].matched) out.push_back(m[2]);
    out.push_back(m[3]);
  }
  return out;
}

TEST(ReadmeCommands, EveryOptionOfEveryCommandIsInItsRow) {
  std::ifstream in(std::filesystem::path(BLOCKSIM_SOURCE_DIR) / "README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::vector<std::string> commands = {"run",     "validate", "graph", "blocks", "robot",
                                             "metrics", "plot",     "tune",  "sweep",  "study"};
  size_t checked = 0;
  for (const std::string& c : commands) {
    const std::string row = command_row(readme, c);
    ASSERT_FALSE(row.empty()) << "README's command table has no row for `blocksim " << c << "`";
    const auto help = testing::run_blocksim({c, "--help"});
    ASSERT_EQ(help.status, 0) << help.err;
    for (const std::string& o : options_of(help.out)) {
      // An option is written as itself, followed by a space, a bracket or a bar ("-q\|--quiet").
      const std::regex written("(^|[ `\\[|])" + std::regex_replace(o, std::regex("-"), "\\-") + "([ \\]`\\\\|]|$)");
      EXPECT_TRUE(std::regex_search(row, written)) << "`blocksim " << c << " " << o << "` is not in its README row";
      ++checked;
    }
  }
  EXPECT_GT(checked, 40u);  // the options were found at all
  EXPECT_NE(readme.find("`blocksim --version`"), std::string::npos);
}

}  // namespace
}  // namespace blocksim
