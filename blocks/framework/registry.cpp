#include "blocks/framework/registry.hpp"

#include <cctype>
#include <stdexcept>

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

namespace {

using InfoMap = std::map<std::string, BlockInfo>;

const BlockInfo* find_in(const InfoMap& infos, const std::string& type) {
  auto it = infos.find(type);
  return it == infos.end() ? nullptr : &it->second;
}

// A doc as its block's .cpp writes it (a raw string over several indented lines, say) as one paragraph.
std::string one_paragraph(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (!std::isspace(static_cast<unsigned char>(c)))
      out += c;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  if (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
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
  info.doc = one_paragraph(info.doc);
  const std::string type = info.type;
  infos_[type] = std::move(info);
}

void Registry::add_structure(BlockInfo info) {
  refuse_duplicate(info.type);
  info.doc = one_paragraph(info.doc);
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
