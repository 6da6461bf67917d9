#include "blocks/framework/registry.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace blocksim {

const char* to_string(SampleTime s) {
  switch (s) {
    case SampleTime::Inherited:
      return "inherited";
    case SampleTime::Continuous:
      return "continuous";
    case SampleTime::ContinuousOrDiscrete:
      return "continuous (or discrete with sample_time)";
    case SampleTime::Discrete:
      return "discrete (needs sample_time)";
    case SampleTime::Constant:
      return "constant";
    case SampleTime::PiecewiseConstant:
      return "piecewise constant (changes only at major steps)";
    case SampleTime::LogTimes:
      return "log times (solver log_dt)";
  }
  return "?";
}

// In place (the write position never passes the read position), and with the C locale's white space
// spelled out (the program never sets another), not a call of isspace per character.
std::string one_paragraph(std::string text) {
  const auto space = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
  size_t n = 0;
  for (const char c : text) {
    if (!space(c))
      text[n++] = c;
    else if (n > 0 && text[n - 1] != ' ')
      text[n++] = ' ';
  }
  if (n > 0 && text[n - 1] == ' ') --n;
  text.resize(n);
  return text;
}

namespace {

using InfoMap = std::map<std::string, BlockInfo>;

const BlockInfo* find_in(const InfoMap& infos, const std::string& type) {
  auto it = infos.find(type);
  return it == infos.end() ? nullptr : &it->second;
}

std::vector<std::string> types_in(const InfoMap& infos) {
  std::vector<std::string> out;
  for (const auto& [type, info] : infos) out.push_back(type);
  return out;
}

}  // namespace

void Registry::refuse_duplicate(const std::string& type) const {
  if (infos_.count(type) != 0 || structure_.count(type) != 0)
    throw std::logic_error("block type '" + type + "' is registered twice");
}

void Registry::add(const std::string& kind, BlockInfo info) {
  refuse_duplicate(info.type);
  info.kind = kind;
  const std::string type = info.type;
  infos_[type] = std::move(info);
}

void Registry::add_structure(BlockInfo info) {
  refuse_duplicate(info.type);
  const std::string type = info.type;
  structure_[type] = std::move(info);
}

const BlockInfo* Registry::find(const std::string& type) const {
  return find_in(infos_, type);
}
std::vector<std::string> Registry::types() const {
  return types_in(infos_);
}
const BlockInfo* Registry::find_structure(const std::string& type) const {
  return find_in(structure_, type);
}
std::vector<std::string> Registry::structure_types() const {
  return types_in(structure_);
}

}  // namespace blocksim
