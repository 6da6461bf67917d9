#include "tests/support/run_python.hpp"

#include <array>
#include <cstdio>

namespace blocksim::testing {

std::string run_python(const TempDir& dir, const std::string& script, int& status) {
  const std::string path = dir.write("check.py", script);
  const std::string cmd = "/usr/bin/python3 " + path + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) {
    status = -1;
    return "popen failed";
  }
  std::string out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) out += buf.data();
  status = pclose(pipe);
  return out;
}

}  // namespace blocksim::testing
