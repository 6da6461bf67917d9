#include "util/yaml_util.hpp"

#include <yaml-cpp/depthguard.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace blocksim {

namespace {

constexpr size_t kMaxFileBytes = 16u << 20;  // a diagram is kilobytes (a 10^5-wide constant ~2 MiB)
constexpr int kMaxDepth = 64;                // deeper nesting is a mistake (and would recurse deeply)
// Values visited, counting a node once per alias that reaches it: a few aliases nested ten deep ("billion
// laughs") would otherwise make every later pass over the tree take hours.
constexpr long kMaxNodes = 1'000'000;

SourceLoc at(const std::string& file, int line0, int col0) {
  return {file, line0 + 1, col0 + 1};
}

// yaml-cpp accepts tabs and bytes that are not UTF-8 in places; users get a clear message instead.
void check_text(const std::string& text, const std::string& file) {
  int line = 0, col = 0;
  bool line_start = true;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line, col = 0, line_start = true, ++i;
      continue;
    }
    if (c == '\t' && line_start)
      throw InputError(at(file, line, col), "tab character in indentation (YAML indents with spaces)");
    if (c != ' ') line_start = false;
    int len = 1;
    if (c >= 0x80) {
      len = (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
      bool ok = len > 0 && i + static_cast<size_t>(len) <= text.size();
      for (int k = 1; ok && k < len; ++k)
        ok = (static_cast<unsigned char>(text[i + static_cast<size_t>(k)]) >> 6) == 0x2;
      if (!ok) throw InputError(at(file, line, col), "the file is not valid UTF-8 text");
    } else if (c < 0x20 && c != '\t' && c != '\r') {
      throw InputError(at(file, line, col), "control character (byte " + std::to_string(c) + ") in the file");
    }
    i += static_cast<size_t>(len), ++col;
  }
}

// Walks the loaded tree once: depth, duplicate and non-text keys, the node budget, and the last quoted scalar
// (yaml-cpp accepts a quoted string that is never closed and lets it swallow the rest of the file).
class TreeCheck {
 public:
  TreeCheck(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  void run(const YAML::Node& root) {
    visit(root, 0);
    check_last_quote();
  }

 private:
  void visit(const YAML::Node& node, int depth) {
    if (depth > kMaxDepth)
      throw InputError(loc_of(node, file_), "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    if (++nodes_ > kMaxNodes) {
      throw InputError(loc_of(node, file_),
                       "the file holds more than " + std::to_string(kMaxNodes) + " values",
                       {"YAML aliases (*name) count once per use; a diagram needs far fewer"});
    }
    if (node.IsScalar()) {
      note_quote(node);
    } else if (node.IsMap()) {
      std::set<std::string> seen;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar())
          throw InputError(loc_of(kv.first, file_), "a key must be a plain name, not a list or map");
        note_quote(kv.first);
        const std::string key = kv.first.Scalar();
        if (!seen.insert(key).second)
          throw InputError(loc_of(kv.first, file_), "duplicate key '" + key + "'");
        visit(kv.second, depth + 1);
      }
    } else if (node.IsSequence()) {
      for (const auto& item : node) visit(item, depth + 1);
    }
  }

  void note_quote(const YAML::Node& scalar) {
    const int pos = scalar.Mark().pos;
    if (pos < 0 || static_cast<size_t>(pos) >= text_.size()) return;
    const char c = text_[static_cast<size_t>(pos)];
    if ((c == '"' || c == '\'') && pos > last_quote_)
      last_quote_ = pos, last_quote_loc_ = loc_of(scalar, file_);
  }

  void check_last_quote() const {
    if (last_quote_ < 0) return;
    const char q = text_[static_cast<size_t>(last_quote_)];
    for (size_t i = static_cast<size_t>(last_quote_) + 1; i < text_.size(); ++i) {
      if (q == '"' && text_[i] == '\\') {
        ++i;  // an escaped character, maybe \"
      } else if (text_[i] == q) {
        if (q == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
          ++i;  // '' is a quote inside a single-quoted string
          continue;
        }
        return;
      }
    }
    throw InputError(
        last_quote_loc_,
        std::string("this ") + (q == '"' ? "double" : "single") + "-quoted string is never closed",
        {std::string("it runs to the end of the file; add the closing ") + q});
  }

  const std::string& text_;
  const std::string& file_;
  long nodes_ = 0;
  int last_quote_ = -1;
  SourceLoc last_quote_loc_;  // not a YAML::Node: assigning one Node to another rewrites the tree
};

// The first character that is not blank, a comment or a document marker; line 0 if there is none.
SourceLoc first_content(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    if ((line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
        line.find_first_not_of(" \t\r", 3) == std::string::npos)
      continue;
    return {file, n, static_cast<int>(b) + 1};
  }
  return {file, 0, 0};
}

// A file holds one document. Documents are separated by '---' (or ended by '...') at the start of a line,
// which cannot occur inside a value, so a line scan finds a second one (yaml-cpp's Load reads the first and
// silently drops the rest).
void check_documents(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  bool content = false, ended = false;
  for (int n = 1; std::getline(in, line); ++n) {
    const bool marker = (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    const auto b = line.find_first_not_of(" \t\r", marker ? 3 : 0);
    const bool has_value =
        b != std::string::npos && line[b] != '#' && !(line[b] == '%' && !content && b == 0);
    if (marker && line[0] == '.') {
      ended = content;
      continue;
    }
    if ((marker && content) || (has_value && ended)) {
      throw InputError({file, n, 1}, "a second YAML document in the file",
                       {"a file holds one document; everything after the first one would be ignored"});
    }
    content = content || has_value;
  }
}

}  // namespace

bool number_out_of_range(const std::string& text) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno == ERANGE && std::isinf(v);
}

SourceLoc loc_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return {file, 0, 0};
  return at(file, m.line, m.column);
}

YAML::Node load_yaml_text(const std::string& text, const std::string& name) {
  check_text(text, name);
  // Nesting depth check on the raw text first (fast, and a clear message): yaml-cpp's parser recurses once
  // per level. Brackets inside quoted strings count too; no real file has 64 of them nested.
  int depth = 0, max_depth = 0, line = 0, col = 0;
  for (char c : text) {
    if (c == '\n')
      ++line, col = 0;
    else
      ++col;
    if (c == '[' || c == '{') max_depth = std::max(max_depth, ++depth);
    if ((c == ']' || c == '}') && depth > 0) --depth;
    if (max_depth > kMaxDepth)
      throw InputError({name, line + 1, col}, "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
  }
  check_documents(text, name);
  YAML::Node root;
  try {
    root = YAML::Load(text);                // not LoadAll: it loops forever on some malformed input (",*")
  } catch (const YAML::DeepRecursion& e) {  // block nesting ("- - - - …"), which the scan above does not see
    throw InputError(at(name, e.mark.line, e.mark.column),
                     "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
  } catch (const YAML::Exception& e) {
    throw InputError(at(name, e.mark.line, e.mark.column), "malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) {
    // yaml-cpp also gives null for some garbage it cannot read (",*"): only a file with nothing in it is
    // empty.
    const SourceLoc first = first_content(text, name);
    if (first.line == 0) throw InputError({name, 1, 1}, "the file is empty");
    std::istringstream in(text);
    std::string line;
    for (int n = 0; n < first.line; ++n) std::getline(in, line);
    line = line.substr(static_cast<size_t>(first.col - 1));
    line = line.substr(0, line.find_last_not_of(" \t\r") + 1);
    if (line == "~" || line == "null" || line == "Null" || line == "NULL") {
      throw InputError(first, "the file holds only a null value");
    }
    throw InputError(first, "malformed YAML: no value could be read from the file");
  }
  TreeCheck(text, name).run(root);
  return root;
}

YAML::Node load_yaml_file(const std::string& path, const std::string& kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError({path, 0, 0}, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, std::string("cannot open file: ") + std::strerror(errno));
  const std::string limit = std::to_string(kMaxFileBytes >> 20) + " MiB";
  // A regular file is judged by its size before a byte is read, so a huge file fails at once.
  if (fs::is_regular_file(path, ec)) {
    const auto size = fs::file_size(path, ec);
    if (!ec && size > kMaxFileBytes) {
      throw InputError({path, 1, 1}, "file is too large (" + std::to_string(size >> 20) + " MiB) to be " +
                                         kind + "; the limit is " + limit);
    }
  }
  // Read with a cap: pipes and devices (/dev/zero) have no size.
  std::string text;
  std::vector<char> buf(1 << 16);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw InputError({path, 1, 1}, "input is larger than " + limit + ", the limit for " + kind);
  }
  return load_yaml_text(text, path);
}

void require_map(const YAML::Node& node, const std::string& file, const std::string& what) {
  if (!node.IsMap()) throw InputError(loc_of(node, file), what + " must be a map of key: value");
}

void check_keys(const YAML::Node& map, const std::string& file, const std::vector<std::string>& allowed,
                const std::string& what) {
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (ok) continue;
    InputError err(loc_of(kv.first, file), "unknown key '" + key + "' in " + what);
    const std::string guess = closest_match(key, allowed);
    if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
    throw err;
  }
}

double yaml_number(const YAML::Node& node, const std::string& file, const std::string& what) {
  double v = 0;
  if (node.IsScalar() && number_out_of_range(node.Scalar())) {
    throw InputError(loc_of(node, file),
                     what + ": " + node.Scalar() + " is beyond the range of numbers (about ±1.8e308)");
  }
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v)) {
    throw InputError(loc_of(node, file), what + " must be a number");
  }
  if (!std::isfinite(v)) throw InputError(loc_of(node, file), what + " must be a finite number");
  return v;
}

std::string yaml_string(const YAML::Node& node, const std::string& file, const std::string& what) {
  if (!node.IsScalar()) throw InputError(loc_of(node, file), what + " must be text");
  return node.Scalar();
}

std::uint64_t yaml_whole(const YAML::Node& node, const std::string& file, const std::string& what,
                         std::uint64_t lo, std::uint64_t hi) {
  const SourceLoc loc = loc_of(node, file);
  if (!node.IsScalar()) throw InputError(loc, what + " must be a whole number");
  const std::string& s = node.Scalar();
  std::uint64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw InputError(loc, what + " must be a whole number, got '" + s + "'");
  if (v < lo || v > hi)
    throw InputError(
        loc, what + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + s);
  return v;
}
}  // namespace blocksim
