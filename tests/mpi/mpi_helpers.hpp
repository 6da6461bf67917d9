#pragma once
// Running blocksim on MPI ranks from a test: mpirun found on PATH, started with --oversubscribe (more ranks
// than this machine's cores) and allowed to run as root (CI containers), and the processes of its ranks.
#include <sys/types.h>

#include <string>
#include <vector>

#include "tests/support/run_blocksim.hpp"

namespace blocksim::testing {

// The path of mpirun, "" when it is not installed (then the MPI tests skip, saying so).
std::string mpirun_path();

// Environment for mpirun: Open MPI refuses root without these two variables.
ProcessOptions mpi_options();

// `mpirun --oversubscribe -np RANKS blocksim ARGS…`.
std::vector<std::string> mpirun_args(int ranks, const std::vector<std::string>& blocksim_args);
ProcessResult run_mpi(int ranks, const std::vector<std::string>& blocksim_args);

// The pid of the process of rank `rank` among the children of mpirun `launcher` (read from /proc: each
// rank's OMPI_COMM_WORLD_RANK), -1 while there is none.
pid_t rank_pid(pid_t launcher, int rank);

// The first line of `text` that contains `part` ("" if none), for messages that must appear once.
std::string line_with(const std::string& text, const std::string& part);

}  // namespace blocksim::testing
