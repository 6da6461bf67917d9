// libFuzzer target: a robot file (diagrams/robots/*.yaml) from arbitrary bytes through load_robot, which
// every diagram's robot block and `blocksim robot` use; then what `blocksim robot MODEL fkine` computes at
// q = 0 and the dynamics there (inertia matrix, inverse dynamics), so a model the loader lets through must be
// one the code can use. Built and run by tests/fuzz/run.sh (`make fuzz`).
#include <cstddef>
#include <cstdint>

#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"
#include "robot/loader.hpp"
#include "tests/fuzz/fuzz_folder.hpp"

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  blocksim::fuzz::make_folder("fuzz_input.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzz::load_input(data, size, [](const std::string& path) {
    const blocksim::robot::RobotModel model = blocksim::robot::load_robot(path);
    const blocksim::robot::VectorJ zero = blocksim::robot::VectorJ::Zero(model.n);
    blocksim::robot::Workspace ws;
    (void)blocksim::robot::fkine(model, zero);
    (void)blocksim::robot::inertia(model, ws, zero);
    (void)blocksim::robot::rne(model, ws, zero, zero, zero);
  });
}
