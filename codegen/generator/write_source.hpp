#pragma once
// Writes the C++ source of the generated dynamics for a list of robot models: per model a match test and the
// functions of robot/generated_dynamics.hpp, then the table codegen::generated_models() returns.
#include <ostream>
#include <string>
#include <vector>

#include "robot/model.hpp"

namespace blocksim::codegen {

struct ModelToGenerate {
  std::string id;      // C++ identifier stem, unique in the file ("puma560_6")
  std::string source;  // where it came from, for comments and GeneratedDynamics::name
  robot::RobotModel model;
};

void write_source(std::ostream& os, const std::vector<ModelToGenerate>& models);

}  // namespace blocksim::codegen
