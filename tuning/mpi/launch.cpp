#include "tuning/mpi/launch.hpp"

#include <sched.h>

#include <cstdlib>
#include <string>

namespace blocksim::mpi {

int launched_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* v = std::getenv(name); v && *v) {
      const int n = std::atoi(v);
      return n > 0 ? n : 1;
    }
  }
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

unsigned affinity_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  const int n = CPU_COUNT(&set);
  return n > 0 ? static_cast<unsigned>(n) : 1u;
}

}  // namespace blocksim::mpi
