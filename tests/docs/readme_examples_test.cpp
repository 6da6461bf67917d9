// The README (and docs/*.md) as a test: every shell block marked `<!-- example -->` is run command by command
// in a scratch folder, and what each command prints (stdout and stderr, in order) must be the lines the block
// shows under it. A `…` in a shown line matches any text (a time, a path that differs per machine); a command
// shown without output is run and must succeed; one whose output shows `error:` may fail.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace blocksim {
namespace {

namespace fs = std::filesystem;

struct Example {
  std::string file;  // relative to the source tree
  int line = 0;      // of the command
  std::string command;
  std::vector<std::string> shown;  // the lines under it
};

// The marked blocks of one Markdown file.
std::vector<Example> examples_in(const std::string& relative) {
  std::ifstream in(fs::path(BLOCKSIM_SOURCE_DIR) / relative);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<Example> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] != "<!-- example -->") continue;
    if (i + 1 >= lines.size() || lines[i + 1].rfind("```", 0) != 0) {
      ADD_FAILURE() << relative << ":" << i + 1 << ": <!-- example --> is not followed by a fenced block";
      continue;
    }
    for (i += 2; i < lines.size() && lines[i].rfind("```", 0) != 0; ++i) {
      if (lines[i].rfind("$ ", 0) == 0) {
        Example e{relative, static_cast<int>(i + 1), lines[i].substr(2), {}};
        // A command continued over lines with a trailing backslash.
        while (!e.command.empty() && e.command.back() == '\\' && i + 1 < lines.size()) {
          e.command.pop_back();
          e.command += " " + lines[++i];
        }
        out.push_back(std::move(e));
      } else if (!out.empty() && out.back().file == relative) {
        out.back().shown.push_back(lines[i]);
      }
    }
  }
  return out;
}

// Does `actual` match `shown`, where each `…` in `shown` stands for any text?
bool matches(const std::string& shown, const std::string& actual) {
  const std::string ellipsis = "…";
  std::vector<std::string> parts;
  for (size_t at = 0;;) {
    const size_t next = shown.find(ellipsis, at);
    parts.push_back(shown.substr(at, next == std::string::npos ? std::string::npos : next - at));
    if (next == std::string::npos) break;
    at = next + ellipsis.size();
  }
  if (parts.size() == 1) return shown == actual;
  if (actual.rfind(parts.front(), 0) != 0) return false;
  size_t pos = parts.front().size();
  for (size_t k = 1; k + 1 < parts.size(); ++k) {
    const size_t found = actual.find(parts[k], pos);
    if (found == std::string::npos) return false;
    pos = found + parts[k].size();
  }
  const std::string& last = parts.back();
  return actual.size() >= pos + last.size() && actual.compare(actual.size() - last.size(), last.size(), last) == 0;
}

struct Output {
  int status = 0;
  std::vector<std::string> lines;
};

// Runs `command` with sh in `dir`, `blocksim` being the binary under test.
Output run_in(const std::string& dir, std::string command) {
  for (const std::string name : {"build/bin/blocksim", "blocksim"}) {
    if (command.rfind(name + " ", 0) == 0) {
      command = std::string(BLOCKSIM_BINARY) + command.substr(name.size());
      break;
    }
  }
  const std::string shell = "cd '" + dir + "' && { " + command + " ; } 2>&1";
  Output out;
  FILE* pipe = popen(shell.c_str(), "r");
  if (pipe == nullptr) return {-1, {"popen failed"}};
  std::string text;
  std::array<char, 4096> buf{};
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), pipe)) > 0;) text.append(buf.data(), n);
  out.status = pclose(pipe);
  std::istringstream lines(text);
  for (std::string l; std::getline(lines, l);) out.lines.push_back(l);
  return out;
}

// A scratch folder that looks like the source tree to the commands: its diagrams (read), and empty docs
// folders for the figures a command writes.
void lay_out(const testing::TempDir& dir) {
  const fs::path src(BLOCKSIM_SOURCE_DIR), root(dir.path());
  fs::create_directory_symlink(src / "diagrams", root / "diagrams");
  fs::create_directories(root / "docs" / "figures");
  fs::create_directories(root / "docs" / "img");
  if (fs::exists(src / "docs" / "examples")) fs::create_directory_symlink(src / "docs" / "examples", root / "docs" / "examples");
}

std::vector<std::string> documents() {
  std::vector<std::string> out{"README.md"};
  for (const auto& e : fs::directory_iterator(fs::path(BLOCKSIM_SOURCE_DIR) / "docs")) {
    if (e.path().extension() == ".md") out.push_back("docs/" + e.path().filename().string());
  }
  return out;
}

TEST(ReadmeExamples, EveryMarkedCommandPrintsWhatTheDocsShow) {
  std::vector<Example> all;
  for (const std::string& doc : documents()) {
    for (auto& e : examples_in(doc)) all.push_back(std::move(e));
  }
  // The README's worked examples are marked: a test that finds none tests nothing.
  ASSERT_GE(all.size(), 10u);
  // One scratch folder per document, so that a block's later commands read what its earlier ones wrote.
  std::string current;
  std::unique_ptr<testing::TempDir> dir;
  for (const Example& e : all) {
    if (e.file != current) {
      dir = std::make_unique<testing::TempDir>();
      lay_out(*dir);
      current = e.file;
    }
    const Output out = run_in(dir->path(), e.command);
    const std::string where = e.file + ":" + std::to_string(e.line) + ": $ " + e.command;
    bool may_fail = false;
    for (const auto& l : e.shown) may_fail = may_fail || l.find("error:") != std::string::npos;
    if (!may_fail) {
      EXPECT_EQ(out.status, 0) << where;
    }
    if (e.shown.empty()) continue;
    std::string diff;
    const size_t n = std::max(e.shown.size(), out.lines.size());
    for (size_t k = 0; k < n; ++k) {
      const std::string shown = k < e.shown.size() ? e.shown[k] : "<nothing>";
      const std::string actual = k < out.lines.size() ? out.lines[k] : "<nothing>";
      if (!matches(shown, actual)) diff += "  shown:   " + shown + "\n  printed: " + actual + "\n";
    }
    EXPECT_TRUE(diff.empty()) << where << "\n" << diff;
  }
}

TEST(ReadmeExamples, TheEllipsisMatchesAnyText) {
  EXPECT_TRUE(matches("solve_seconds …", "solve_seconds 0.0189"));
  EXPECT_TRUE(matches("a … b … c", "a x b y c"));
  EXPECT_FALSE(matches("a … b", "a x c"));
  EXPECT_FALSE(matches("exact", "exact "));
  EXPECT_TRUE(matches("…", ""));
}

}  // namespace
}  // namespace blocksim
