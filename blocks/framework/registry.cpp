#include "blocks/framework/registry.hpp"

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
    case SampleTime::LogTimes:
      return "log times (solver log_dt)";
  }
  return "?";
}

void Registry::add(const std::string& kind, BlockInfo info) {
  info.kind = kind;
  const std::string type = info.type;
  infos_[type] = std::move(info);
}

const BlockInfo* Registry::find(const std::string& type) const {
  auto it = infos_.find(type);
  return it == infos_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::types() const {
  std::vector<std::string> out;
  for (const auto& [type, info] : infos_) out.push_back(type);
  return out;
}

void Registry::add_structure(BlockInfo info) {
  const std::string type = info.type;
  structure_[type] = std::move(info);
}

const BlockInfo* Registry::find_structure(const std::string& type) const {
  auto it = structure_.find(type);
  return it == structure_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::structure_types() const {
  std::vector<std::string> out;
  for (const auto& [type, info] : structure_) out.push_back(type);
  return out;
}

}  // namespace blocksim
