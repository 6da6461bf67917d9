#pragma once
// The robots whose dynamics the build compiled (blocksim_codegen, codegen/generator/main.cpp, writes them from the shipped robot
// files), and the switch that makes a model use them.
#include <span>

#include "robot/generated_dynamics.hpp"
#include "robot/model.hpp"

namespace blocksim::codegen {

// Every generated model, in the order the build listed the robot files (defined in the generated source).
std::span<const robot::GeneratedDynamics> generated_models();

// Points model.generated at the compiled code that was generated for a model of the same geometry, joint
// count and zero terms, and returns true; leaves it (nullptr: the generic kernels) and returns false when
// there is none.
bool use_generated_dynamics(robot::RobotModel& model);

// Process-wide, default on: off makes use_generated_dynamics() attach nothing, so every model built after
// it runs on the generic kernels (side-by-side benchmarks; `blocksim robot --generic` is per call).
void enable_generated_dynamics(bool on);

}  // namespace blocksim::codegen
