#pragma once
// Starting on MPI ranks: whether this process was started by an MPI launcher, and joining the other ranks.
// Started without one, blocksim never initialises MPI, so it behaves (and costs) exactly as without MPI.
#include <iosfwd>
#include <memory>

#include "tuning/cluster.hpp"

namespace blocksim::mpi {

// The number of processes the launcher started (mpirun sets OMPI_COMM_WORLD_SIZE, PMI-1/2 launchers such as
// srun PMI_SIZE), 1 for a launcher that says no size (PMIx: PMIX_RANK only), 0 when not started by one.
int launched_size();

// Cores this process may run on (its CPU affinity: under mpirun or srun the cores the rank was bound to), at
// least 1.
unsigned affinity_cores();

// Joins the job's ranks (MPI_Init_thread, MPI_THREAD_FUNNELED: only the main thread calls MPI) when started
// by a launcher; null otherwise. Throws std::runtime_error when started by one but built without MPI. The
// returned object finalises MPI when it goes (rank 0: after telling the other ranks to stop).
std::unique_ptr<tuning::Cluster> join_if_launched();

// Whether this blocksim was built with MPI (for the program linked without it: whether blocksim-mpi was).
bool built_with_mpi();

// Started by a launcher, the blocksim of a build with MPI, which is linked without Open MPI's libraries,
// replaces itself with blocksim-mpi beside it (tuning/mpi/handover.cpp): the same arguments and environment.
// Returns when there is nothing to hand over to: not started by a launcher, blocksim-mpi itself, a build
// without MPI, or no blocksim-mpi (join_if_launched then says so).
void hand_over_if_launched(char** argv);

}  // namespace blocksim::mpi
