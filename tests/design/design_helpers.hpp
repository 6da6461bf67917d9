#pragma once
// Shared by the design tests: a diagram written into a temporary folder and linearised in-process.
#include <fstream>
#include <memory>
#include <string>

#include "design/linearize.hpp"
#include "tests/support/temp_dir.hpp"

namespace blocksim::testing {

inline std::string write_diagram(const TempDir& dir, const std::string& name, const std::string& yaml) {
  const std::string path = dir.path() + "/" + name;
  std::ofstream(path) << yaml;
  return path;
}

inline design::LinearModel linearize_file(const std::string& path, design::LinearizeOptions o, const ParameterSet& set = {}) {
  auto d = Diagram::load(path, set);
  design::DiagramFunction f(d, o, d->solver());
  return f.linearize(f.x0(), Eigen::VectorXd::Zero(f.nu()));
}

}  // namespace blocksim::testing
