// blocksim built without MPI (CMake found none): it runs in one process, and refuses to be one of many
// copies started by mpirun or srun, each of which would do the whole job and write the same files.
#include <stdexcept>

#include "tuning/mpi/launch.hpp"

namespace blocksim::mpi {

bool built_with_mpi() {
  return false;
}

void hand_over_if_launched(char** /*argv*/) {}  // there is no program with MPI

std::unique_ptr<tuning::Cluster> join_if_launched() {
  if (launched_size() == 0) return nullptr;
  throw std::runtime_error(
      "this blocksim was built without MPI, so it cannot share the work of mpirun/srun's ranks "
      "(install libopenmpi-dev, run cmake again and rebuild; or run blocksim without mpirun)");
}

}  // namespace blocksim::mpi
