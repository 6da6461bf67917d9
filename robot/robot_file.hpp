#pragma once
// Where a robot name or path written in a diagram is found. First match wins: a path relative to the
// diagram's folder (or absolute), a file of that name next to the diagram, then robots/ and diagrams/robots/
// of the diagram's folder and each folder above it, then ./diagrams/robots (robot_search_dirs).
#include <string>
#include <vector>

namespace blocksim::robot {

// The file's path, or "" when there is none.
std::string find_robot_file(const std::string& name, const std::string& diagram_dir);

// Every folder find_robot_file() looks in, in its order (for "did you mean" and error notes).
std::vector<std::string> robot_lookup_dirs(const std::string& diagram_dir);

// The robot names those folders hold.
std::vector<std::string> known_robots(const std::string& diagram_dir);

}  // namespace blocksim::robot
