// blocksim in a build that has Open MPI: the program everyone starts is linked without it, and started by
// mpirun or srun it replaces itself with blocksim-mpi, built beside it from the same sources with MPI
// (tuning/mpi/cluster.cpp). Open MPI's nine shared libraries (libmpi, open-pal, open-rte, hwloc, libevent,
// ...) cost every start of the program about 1.4 ms to map and relocate, more than a stiff diagram's solve
// takes, and only a run on MPI ranks uses them.
#include <limits.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

#include "tuning/mpi/launch.hpp"

namespace blocksim::mpi {

namespace {

// blocksim-mpi in the folder of this program's own file (build/bin, or wherever both were installed).
std::string mpi_program() {
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return {};
  const std::string path(self, static_cast<size_t>(n));
  const auto slash = path.rfind('/');
  return (slash == std::string::npos ? std::string(".") : path.substr(0, slash)) + "/blocksim-mpi";
}

}  // namespace

bool built_with_mpi() {
  return true;
}

void hand_over_if_launched(char** argv) {
  if (launched_size() == 0) return;
  const std::string program = mpi_program();
  if (program.empty() || ::access(program.c_str(), X_OK) != 0) return;  // join_if_launched says so
  ::execv(program.c_str(), argv);  // the same arguments and environment (the launcher's variables)
}

std::unique_ptr<tuning::Cluster> join_if_launched() {
  if (launched_size() == 0) return nullptr;
  throw std::runtime_error("started by mpirun/srun, but " + mpi_program() +
                           ", the blocksim that runs on MPI ranks, could not be started (build it: it is built "
                           "beside blocksim when CMake finds Open MPI)");
}

}  // namespace blocksim::mpi
