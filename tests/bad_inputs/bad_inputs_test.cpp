// The corpus of broken inputs (tests/bad_inputs/README.md), each run through the real blocksim binary: the
// exact first line of stderr (golden NAME.expected), the exit status, no crash, no hang, and no output file
// left behind that looks complete. Runtime faults (runtime/) must stop with exit 1 and leave only valid
// .partial CSV files.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/run_blocksim.hpp"

namespace blocksim {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::TempDir;

const fs::path kCorpus = fs::path(BLOCKSIM_SOURCE_DIR) / "tests" / "bad_inputs";
// A hang guard, not a timing: the child gets SIGALRM after this long (generous for sanitizer builds).
constexpr unsigned kTimeoutSeconds = 120;

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

using Outcome = testing::ProcessResult;

// Runs blocksim with `args` in folder `cwd`, under the hang guard.
Outcome run_blocksim(const std::vector<std::string>& args, const fs::path& cwd) {
  return testing::run_blocksim(args, testing::ProcessOptions().in(cwd.string()).timeout(kTimeoutSeconds));
}

// What went wrong besides the message: a signal, a hang, or a sanitizer report (ASan/UBSan/LSan exit non-zero
// with a report on stderr).
void expect_no_crash(const Outcome& r) {
  EXPECT_EQ(r.signal, 0) << (r.signal == SIGALRM
                                 ? "hung: killed after " + std::to_string(kTimeoutSeconds) + " s"
                                 : std::string("killed by signal ") + strsignal(r.signal))
                         << "\nstderr:\n"
                         << r.err;
  EXPECT_EQ(r.err.find("Sanitizer"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("runtime error:"), std::string::npos) << r.err;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A .partial file must be CSV that a reader can trust up to its end: a header "t,...", then rows with as
// many fields, every field a finite number, time never decreasing, and a final newline (no half row).
void expect_valid_partial_csv(const fs::path& p) {
  const std::string text = read_file(p);
  ASSERT_FALSE(text.empty()) << p;
  EXPECT_EQ(text.back(), '\n') << p << " ends in the middle of a row";
  std::istringstream in(text);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  ASSERT_EQ(line.rfind("t,", 0), 0u) << p << ": header " << line;
  const auto fields = static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  double last_t = -INFINITY;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    const std::vector<std::string> cells = testing::csv_fields(line);
    ASSERT_EQ(cells.size(), fields) << p << " row " << row << ": " << line;
    for (const auto& c : cells) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      ASSERT_TRUE(!c.empty() && end == c.c_str() + c.size() && std::isfinite(v))
          << p << " row " << row << ": '" << c << "' is not a finite number";
    }
    const double t = std::strtod(cells[0].c_str(), nullptr);
    EXPECT_GE(t, last_t) << p << " row " << row;  // an event logs its left and right limits at one t
    last_t = t;
  }
}

// ---- the corpus ----

enum class Kind { Diagram, Robot, Runtime, Tune, Study, Design, Inspect };

struct Entry {
  Kind kind;
  std::string rel;                                // path relative to the folder it runs in
  std::string golden;                             // the expected first line of stderr
  std::string known_defect;                       // NAME.known_defect: reported, not failed (see README)
  std::function<void(const fs::path&)> generate;  // generated entries: writes `rel` under the folder
  std::vector<std::string> args;                  // design/: NAME.args, the command and its options
  int exit = 2;                                   // design/: NAME.exit if there is one
};

const char* kind_dir(Kind k) {
  switch (k) {
    case Kind::Diagram:
      return ".";
    case Kind::Robot:
      return "robots";
    case Kind::Runtime:
      return "runtime";
    case Kind::Tune:
      return "tune";
    case Kind::Study:
      return "study";
    case Kind::Design:
      return "design";
    case Kind::Inspect:
      return "inspect";
  }
  return ".";
}

std::string trim_newline(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

// ---- generated entries: too big to commit, written into a temp folder at test time ----

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

const std::string kTail =
    "  - {name: out, type: terminator}\n"
    "connections:\n"
    "  - src -> out\n";

// The nesting and size attacks, on diagrams (key "blocks") and robot files ("links") alike.

// 100000 nested flow lists: must not overflow the stack.
std::string deep_flow_nesting(const std::string& key) {
  return "name: deep\n" + key + ": " + std::string(100000, '[') + "\n";
}

// 100000 nested block sequences on one line ("- - - …"), which no bracket count sees.
std::string deep_block_nesting(const std::string& key) {
  std::string s = "name: deep\n" + key + ":\n  ";
  for (int i = 0; i < 100000; ++i) s += "- ";
  return s + "x\n";
}

// A valid file followed by a comment up to 50 MB: it must be refused by its size, before it is read.
std::string padded_to_50mb(std::string text) {
  const std::string pad = "# " + std::string(97, 'x') + "\n";
  while (text.size() < 50'000'000) text += pad;
  return text;
}

std::vector<Entry> generated_entries() {
  std::vector<Entry> g;
  // Each generated file is the text its function returns, written when the test runs.
  auto add = [&](Kind kind, std::string rel, std::function<std::string()> text) {
    g.push_back({kind, std::move(rel), "", "", [text](const fs::path& p) { write_text(p, text()); }, {}, 2});
  };
  // A constant of 200000 elements: twice the width limit.
  add(Kind::Diagram, "huge_width.yaml", [] {
    std::string v;
    for (int i = 0; i < 200000; ++i) v += i ? ",0" : "0";
    return "name: huge_width\nblocks:\n  - {name: src, type: constant, params: {value: [" + v + "]}}\n" +
           kTail;
  });
  add(Kind::Diagram, "file_50mb.yaml", [] {
    return padded_to_50mb("name: big\nblocks:\n  - {name: src, type: constant, params: {value: 1}}\n" +
                          kTail);
  });
  add(Kind::Diagram, "deep_flow_nesting.yaml", [] { return deep_flow_nesting("blocks"); });
  add(Kind::Diagram, "deep_block_nesting.yaml", [] { return deep_block_nesting("blocks"); });
  // 100000 nested flow maps in a parameter value.
  add(Kind::Diagram, "deep_param_nesting.yaml", [] {
    std::string s = "name: deep\nblocks:\n  - {name: src, type: constant, params: {value: ";
    for (int i = 0; i < 100000; ++i) s += "{a: ";
    return s + "1\n";
  });
  // A chain of 20000 gains written from its end back to its source: width inference must not give up.
  add(Kind::Diagram, "long_reverse_chain.yaml", [] {
    const int n = 20000;
    std::string s = "name: chain\nsolver: {method: rk4, t_end: 1.0, dt: 0.1}\nblocks:\n";
    s += "  - {name: out, type: terminator}\n";
    for (int i = n; i >= 1; --i) s += "  - {name: g" + std::to_string(i) + ", type: gain, params: {k: 1}}\n";
    s += "  - {name: src, type: constant, params: {value: [1, 2]}}\n";
    s += "  - {name: bad, type: gain, params: {k: [[1, 2, 3]]}}\n";
    s += "connections:\n  - src -> g1\n";
    for (int i = 1; i < n; ++i) s += "  - g" + std::to_string(i) + " -> g" + std::to_string(i + 1) + "\n";
    s += "  - g" + std::to_string(n) + " -> bad\n  - bad -> out\n";
    return s;
  });
  // Robot files: the same nesting and size attacks.
  add(Kind::Robot, "robots/deep_flow_nesting.yaml", [] { return deep_flow_nesting("links"); });
  add(Kind::Robot, "robots/deep_block_nesting.yaml", [] { return deep_block_nesting("links"); });
  add(Kind::Robot, "robots/file_50mb.yaml", [] {
    std::string text = "name: big\nlinks:\n";
    for (int i = 0; i < 6; ++i)
      text += "  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}\n";
    return padded_to_50mb(text);
  });
  return g;
}

std::string generated_golden_path(const Entry& e) {
  return (kCorpus / "generated" / (fs::path(e.rel).parent_path() / fs::path(e.rel).stem()).string())
             .string() +
         ".expected";
}

std::vector<Entry> corpus() {
  std::vector<Entry> out;
  for (Kind kind : {Kind::Diagram, Kind::Robot, Kind::Runtime, Kind::Tune, Kind::Study, Kind::Design, Kind::Inspect}) {
    const fs::path dir = kCorpus / kind_dir(kind);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& f : fs::directory_iterator(dir)) {
      // inspect/: a scope CSV or a run or study folder, each with its NAME.expected
      if (kind == Kind::Inspect ? f.path().extension() != ".expected" : f.path().extension() == ".yaml")
        files.push_back(f.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      Entry e;
      e.kind = kind;
      e.rel =
          kind == Kind::Diagram ? f.filename().string() : (fs::path(kind_dir(kind)) / f.filename()).string();
      fs::path base = f;
      base.replace_extension();
      e.golden = trim_newline(read_file(base.string() + ".expected"));
      e.known_defect = trim_newline(read_file(base.string() + ".known_defect"));
      if (kind == Kind::Design) {
        std::istringstream args(read_file(base.string() + ".args"));
        for (std::string line; std::getline(args, line);) e.args.push_back(line);
        const std::string exit = trim_newline(read_file(base.string() + ".exit"));
        if (!exit.empty()) e.exit = std::stoi(exit);
      }
      out.push_back(std::move(e));
    }
  }
  for (auto& e : generated_entries()) {
    e.golden = trim_newline(read_file(generated_golden_path(e)));
    fs::path kd = generated_golden_path(e);
    kd.replace_extension(".known_defect");
    e.known_defect = trim_newline(read_file(kd));
    out.push_back(std::move(e));
  }
  return out;
}

std::string test_name(const ::testing::TestParamInfo<Entry>& info) {
  std::string n = std::string(info.param.generate ? "gen_" : "") + info.param.rel;
  n = fs::path(n).replace_extension().string();  // .yaml (inspect/: .csv, or a folder)
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

// ---- the checks ----

class BadInput : public ::testing::TestWithParam<Entry> {};

std::vector<std::string> command_for(const Entry& e, const std::string& out_dir) {
  switch (e.kind) {
    case Kind::Robot:
      return {"robot", e.rel, "fkine", "--q", "0,0,0,0,0,0"};
    case Kind::Runtime:
      return {"run", e.rel, "--out", out_dir};
    case Kind::Tune:
      return {"tune", e.rel, "--out", out_dir};
    case Kind::Study:
      return {"study", e.rel, "--out", out_dir};
    case Kind::Diagram:
      return {"validate", e.rel};
    case Kind::Inspect:
      return {"inspect", e.rel, "-o", out_dir + "/inspector.html"};
    case Kind::Design: {
      std::vector<std::string> args{e.args.empty() ? "" : e.args.front(), e.rel};
      if (!e.args.empty()) args.insert(args.end(), e.args.begin() + 1, e.args.end());
      return args;
    }
  }
  return {};
}

TEST_P(BadInput, FailsWithTheExpectedMessage) {
  const Entry& e = GetParam();
  ASSERT_FALSE(e.golden.empty()) << "no golden file for " << e.rel;
  TempDir work, out;
  fs::path cwd = kCorpus;
  if (e.generate) {
    e.generate(work.path() / fs::path(e.rel));
    cwd = work.path();
  }
  const Outcome r = run_blocksim(command_for(e, out.path()), cwd);
  expect_no_crash(r);
  const int want_exit = e.kind == Kind::Runtime ? 1 : e.kind == Kind::Design ? e.exit : 2;
  if (!e.known_defect.empty() && (r.status != want_exit || first_line(r.err) != e.golden)) {
    GTEST_SKIP() << "known defect (" << e.known_defect << "): exit " << r.status << ", first line '"
                 << first_line(r.err) << "'; wanted exit " << want_exit << ", '" << e.golden << "'";
  }
  EXPECT_EQ(r.status, want_exit) << "stderr:\n" << r.err;
  EXPECT_EQ(first_line(r.err), e.golden) << "full stderr:\n" << r.err;
  if (e.kind == Kind::Runtime) return;  // the .partial files have their own test
  EXPECT_EQ(files_in(out.path()), std::vector<std::string>{}) << "a failed command left files behind";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpus()), test_name);

std::vector<Entry> entries_of(Kind kind) {
  std::vector<Entry> out;
  for (auto& e : corpus()) {
    if (e.kind == kind) out.push_back(std::move(e));
  }
  return out;
}

// `run` goes through the same loader as `validate` and must fail the same way, writing nothing.
class BadDiagram : public ::testing::TestWithParam<Entry> {};

TEST_P(BadDiagram, RunFailsTheSameWay) {
  const Entry& e = GetParam();
  TempDir work, out;
  fs::path cwd = kCorpus;
  if (e.generate) {
    e.generate(work.path() / fs::path(e.rel));
    cwd = work.path();
  }
  const Outcome r = run_blocksim({"run", e.rel, "--out", out.path() + "/o"}, cwd);
  expect_no_crash(r);
  if (!e.known_defect.empty() && (r.status != 2 || first_line(r.err) != e.golden)) {
    GTEST_SKIP() << "known defect (" << e.known_defect << ")";
  }
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(first_line(r.err), e.golden) << r.err;
  EXPECT_EQ(files_in(out.path()), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadDiagram, ::testing::ValuesIn(entries_of(Kind::Diagram)), test_name);

// ---- runtime faults: what is left on disk ----

class RuntimeFault : public ::testing::TestWithParam<Entry> {};

// The message names the block and the time; every scope file is a .partial of valid CSV; none is final.
TEST_P(RuntimeFault, LeavesOnlyValidPartialFiles) {
  const Entry& e = GetParam();
  TempDir out;
  const Outcome r = run_blocksim({"run", e.rel, "--out", out.path()}, kCorpus);
  expect_no_crash(r);
  ASSERT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(std::regex_search(first_line(r.err), std::regex("^error: block '[^']+'.* at t=[0-9.e+-]+")))
      << r.err;
  const auto files = files_in(out.path());
  ASSERT_FALSE(files.empty()) << "no .partial file was kept";
  for (const auto& f : files) {
    EXPECT_TRUE(f.ends_with(".partial")) << f << " looks like a complete output";
    expect_valid_partial_csv(out.path() / fs::path(f));
  }
}

// An existing output file is replaced only by a complete one: a failed run leaves the old file as it was.
TEST_P(RuntimeFault, KeepsTheOldCompleteFile) {
  const Entry& e = GetParam();
  TempDir first, second;
  ASSERT_EQ(run_blocksim({"run", e.rel, "--out", first.path()}, kCorpus).status, 1);
  const std::string old = "t,x\n0,42\n";
  std::vector<fs::path> finals;
  for (const auto& f : files_in(first.path())) {
    fs::path final_path = second.path() / fs::path(f);
    final_path.replace_extension();  // drop .partial
    write_text(final_path, old);
    finals.push_back(final_path);
  }
  ASSERT_FALSE(finals.empty());
  const Outcome r = run_blocksim({"run", e.rel, "--out", second.path()}, kCorpus);
  expect_no_crash(r);
  EXPECT_EQ(r.status, 1);
  for (const auto& f : finals) EXPECT_EQ(read_file(f), old) << f << " was replaced by a failed run";
}

INSTANTIATE_TEST_SUITE_P(Corpus, RuntimeFault, ::testing::ValuesIn(entries_of(Kind::Runtime)), test_name);

// ---- the corpus itself ----

TEST(BadInputsCorpus, IsLargeEnoughAndEveryGoldenHasItsFile) {
  const auto entries = corpus();
  EXPECT_GE(entries.size(), 60u);
  std::map<std::string, bool> inputs;
  for (const auto& e : entries) {
    inputs[(kCorpus / (e.generate ? "generated" : ".") / e.rel).lexically_normal().string()] = true;
  }
  const std::regex located("^[^:]+:[0-9]+:[0-9]+: error: .+");
  for (const auto& e : entries) {
    EXPECT_FALSE(e.golden.empty()) << e.rel << " has no .expected";
    if (e.kind == Kind::Runtime) continue;
    // design/: the mistakes are in the command line's points, which have no line and column.
    // A numerical failure (exit 1) is "error: …", as every run failure is.
    if (e.kind == Kind::Design && e.golden.starts_with(e.exit == 1 ? "error: " : "<command line>: error: ")) continue;
    // inspect/: a folder with nothing to show has no line and column
    if (e.kind == Kind::Inspect && fs::is_directory(kCorpus / e.rel) && e.golden.starts_with(e.rel + ": error: "))
      continue;
    EXPECT_TRUE(std::regex_match(e.golden, located)) << e.rel << ": golden is not FILE:LINE:COL: error: …";
  }
  // A golden without an input would be a test that silently stopped running.
  for (const auto& f : fs::recursive_directory_iterator(kCorpus)) {
    if (f.path().extension() != ".expected") continue;
    fs::path input = f.path();
    input.replace_extension(".yaml");
    fs::path csv = f.path(), folder = f.path();
    csv.replace_extension(".csv");
    folder.replace_extension();
    EXPECT_TRUE(inputs.count(input.lexically_normal().string()) || inputs.count(csv.lexically_normal().string()) ||
                inputs.count(folder.lexically_normal().string()))
        << f.path() << " has no input";
  }
}

}  // namespace
}  // namespace blocksim
