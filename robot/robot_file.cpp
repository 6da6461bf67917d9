#include "robot/robot_file.hpp"

#include <filesystem>

#include "robot/loader.hpp"

namespace blocksim::robot {

namespace fs = std::filesystem;

std::vector<std::string> robot_lookup_dirs(const std::string& diagram_dir) {
  const fs::path base = diagram_dir.empty() ? fs::path(".") : fs::path(diagram_dir);
  std::vector<std::string> dirs = {base.string()};
  for (auto& d : robot_search_dirs(base.string())) dirs.push_back(std::move(d));
  return dirs;
}

std::string find_robot_file(const std::string& name, const std::string& diagram_dir) {
  const fs::path base = diagram_dir.empty() ? fs::path(".") : fs::path(diagram_dir);
  std::error_code ec;
  const fs::path written(name);
  if (written.is_absolute() && fs::is_regular_file(written, ec)) return name;
  if (written.is_relative() && fs::is_regular_file(base / written, ec)) return (base / written).string();
  return resolve_robot(name, robot_lookup_dirs(diagram_dir));
}

std::vector<std::string> known_robots(const std::string& diagram_dir) {
  std::vector<std::string> known;
  for (const auto& d : robot_lookup_dirs(diagram_dir)) {
    for (auto& r : robot_names(d)) known.push_back(std::move(r));
  }
  return known;
}

}  // namespace blocksim::robot
