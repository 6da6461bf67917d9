#pragma once
// Debian's python3 as a test's reference (scipy, h5py): the tests call /usr/bin/python3, not whichever
// python3 comes first on PATH, since only Debian's has the python3-* packages scripts/setup-deps.sh installs.
#include <string>

#include "tests/support/temp_dir.hpp"

namespace blocksim::testing {

// Writes `script` into `dir` and runs it; its stdout and stderr, and its exit status in `status`.
std::string run_python(const TempDir& dir, const std::string& script, int& status);

}  // namespace blocksim::testing
