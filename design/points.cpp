#include "design/points.hpp"

#include <algorithm>
#include <string>

#include "util/input_error.hpp"
#include "util/number_format.hpp"

namespace blocksim::design {

namespace {

SourceLoc command_line() { return {"<command line>", 0, 0}; }

std::vector<std::string> block_names(const Diagram& d) {
  std::vector<std::string> names;
  for (int b = 0; b < d.num_blocks(); ++b) names.push_back(d.block(static_cast<size_t>(b)).name);
  return names;
}

std::string listed(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

SignalPoint parse_point(const Diagram& d, const std::string& text, const std::string& where) {
  SignalPoint p;
  p.text = text;
  std::string body = text;
  if (!body.empty() && body.back() == ']') {
    const size_t open = body.rfind('[');
    const std::string idx = open == std::string::npos ? "" : body.substr(open + 1, body.size() - open - 2);
    if (idx.empty() || !std::all_of(idx.begin(), idx.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw InputError(command_line(), where + " '" + text + "': the element must be a whole number, as in block.port[0]");
    p.element = std::stoi(idx);
    body = body.substr(0, open);
  }
  const size_t dot = body.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == body.size())
    throw InputError(command_line(), where + " '" + text + "' must name a signal as block.port or block.port[i]");
  const std::string block = body.substr(0, dot), port = body.substr(dot + 1);
  const int b = d.find_block(block);
  if (b < 0) {
    // A subsystem is flattened away: its blocks are NAME/inner.
    std::vector<std::string> inside;
    for (const auto& n : block_names(d)) {
      if (n.starts_with(block + "/")) inside.push_back(n);
    }
    if (!inside.empty())
      throw InputError(command_line(), where + " '" + text + "': '" + block + "' is a subsystem; name a block inside it (" +
                                           listed(inside) + ")");
    const std::string hint = closest_match(block, block_names(d));
    throw InputError(command_line(), where + " '" + text + "': no block '" + block + "' in the diagram" +
                                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  const auto ub = static_cast<size_t>(b);
  const auto& outs = d.output_names(ub);
  const auto it = std::find(outs.begin(), outs.end(), port);
  if (it == outs.end()) {
    const auto& ins = d.input_names(ub);
    const auto in = std::find(ins.begin(), ins.end(), port);
    if (in != ins.end()) {
      const OutputRef src = d.source(ub, static_cast<size_t>(in - ins.begin()));
      std::string feed = "it is not wired";
      if (src.valid())
        feed = "name the signal that feeds it, '" + d.block(src.block).name + "." + d.output_names(src.block)[src.port] + "'";
      throw InputError(command_line(), where + " '" + text + "': '" + port + "' is an input of block '" + block +
                                           "'; a point is a block's output: " + feed);
    }
    throw InputError(command_line(), where + " '" + text + "': block '" + block + "' has no output '" + port +
                                         "' (its outputs: " + listed(outs) + ")");
  }
  p.port = {ub, static_cast<size_t>(it - outs.begin())};
  const int w = d.output_width(ub, p.port.port);
  if (p.element >= w)
    throw InputError(command_line(), where + " '" + text + "': element " + std::to_string(p.element) + " of a signal of width " +
                                         std::to_string(w) + " (elements 0 to " + std::to_string(w - 1) + ")");
  return p;
}

std::vector<int> elements(const Diagram& d, const SignalPoint& p) {
  if (p.element >= 0) return {p.element};
  std::vector<int> e(static_cast<size_t>(d.output_width(p.port.block, p.port.port)));
  for (size_t i = 0; i < e.size(); ++i) e[i] = static_cast<int>(i);
  return e;
}

std::vector<std::string> element_names(const Diagram& d, const SignalPoint& p) {
  const std::string base = d.block(p.port.block).name + "." + d.output_names(p.port.block)[p.port.port];
  const int w = d.output_width(p.port.block, p.port.port);
  std::vector<std::string> names;
  for (int e : elements(d, p)) names.push_back(w == 1 ? base : base + "[" + std::to_string(e) + "]");
  return names;
}

bool reaches(const Diagram& d, const OutputRef& from, const OutputRef& to, const std::vector<OutputRef>& held) {
  // Forward over signals: a block that reads a reached signal may change every one of its outputs.
  const auto n = static_cast<size_t>(d.num_blocks());
  const auto is_held = [&](size_t b, size_t o) {
    return std::any_of(held.begin(), held.end(), [&](const OutputRef& h) { return h.block == b && h.port == o; });
  };
  std::vector<char> reached_block(n, 0);
  std::vector<OutputRef> stack{from};
  std::vector<std::vector<char>> seen(n);
  for (size_t b = 0; b < n; ++b) seen[b].assign(d.output_names(b).size(), 0);
  seen[from.block][from.port] = 1;
  while (!stack.empty()) {
    const OutputRef s = stack.back();
    stack.pop_back();
    if (s.block == to.block && s.port == to.port) return true;
    for (size_t b = 0; b < n; ++b) {
      if (reached_block[b]) continue;
      const auto& srcs = d.compiled(b).sources;
      if (!std::any_of(srcs.begin(), srcs.end(), [&](const OutputRef& r) { return r.valid() && r.block == s.block && r.port == s.port; }))
        continue;
      reached_block[b] = 1;
      for (size_t o = 0; o < seen[b].size(); ++o) {
        if (seen[b][o] || is_held(b, o)) continue;
        seen[b][o] = 1;
        stack.push_back({b, o});
      }
    }
  }
  return false;
}

bool in_loop(const Diagram& d, const OutputRef& p) {
  // The signal feeds back if what reads it reaches any output of its own block.
  const auto& outs = d.output_names(p.block);
  for (size_t o = 0; o < outs.size(); ++o) {
    // Start from the readers of p: reaching p itself again (or a sibling output) closes the loop.
    const auto n = static_cast<size_t>(d.num_blocks());
    for (size_t b = 0; b < n; ++b) {
      const auto& srcs = d.compiled(b).sources;
      if (!std::any_of(srcs.begin(), srcs.end(), [&](const OutputRef& r) { return r.valid() && r.block == p.block && r.port == p.port; }))
        continue;
      if (b == p.block) return true;
      for (size_t bo = 0; bo < d.output_names(b).size(); ++bo) {
        if (reaches(d, {b, bo}, {p.block, o}, {})) return true;
      }
    }
  }
  return false;
}

}  // namespace blocksim::design
