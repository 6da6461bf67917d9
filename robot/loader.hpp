#pragma once
// Robot description files (diagrams/robots/*.yaml): loaded and validated, every mistake reported as
// blocksim::InputError at its file:line:col. The format is documented in diagrams/robots/README.md.
#include <string>
#include <vector>

#include "robot/model.hpp"
#include "util/input_error.hpp"

namespace blocksim::robot {

// Reads and validates a robot file (path as the user wrote it; it appears in error messages).
RobotModel load_robot(const std::string& path);
// The same from text; `file` is the name used in error locations.
RobotModel load_robot_yaml(const std::string& text, const std::string& file);

// MODEL as users write it: an existing file path, or a name ("puma560", "puma560.yaml") looked up in each of
// `search_dirs` in order. Returns the path found, or "" when there is none.
std::string resolve_robot(const std::string& name_or_path, const std::vector<std::string>& search_dirs);
// Names of the robot files (without .yaml) in a folder, for "did you mean" and listings.
std::vector<std::string> robot_names(const std::string& dir);

// Where a bare robot name is looked up, in order: the folders `robots/` and `diagrams/robots/` of `start_dir`
// and of each folder above it (so a diagram anywhere under diagrams/ finds diagrams/robots/), then
// ./diagrams/robots, then `exe_dir`/../../diagrams/robots (the source tree, for build/bin/blocksim).
// Folders that do not exist are left out.
std::vector<std::string> robot_search_dirs(const std::string& start_dir, const std::string& exe_dir = "");

// An angle as robot files write it: a number (rad), "<number>deg", or "[-][k*]pi[/m]". False if malformed.
bool parse_angle(const std::string& text, double& out);

}  // namespace blocksim::robot
