#pragma once
// What every libFuzzer target of tests/fuzz/ shares: the loaders read files, not bytes, and resolve the paths
// inside them (a diagram's subsystem and robot, a tune spec's diagram, a study's tune specs), so each input
// is written to one file inside a private copy of diagrams/ with tests/fuzz/fixtures/ beside it, where the
// shipped files' relative paths resolve and the fuzzer gets past the first reference. Also the one rule of
// every target: InputError is the expected end of bad input; anything else escapes to libFuzzer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "util/input_error.hpp"

namespace blocksim::fuzz {

// Call once from LLVMFuzzerInitialize. Makes the private folder (removed at exit): diagrams/ copied,
// tests/fuzz/fixtures/ copied into its puma560/, where the input is written as `input_name`, and
// tests/bad_inputs/sub/ copied to its sub/. Returns the input's path (the fixtures are beside it).
const std::string& make_folder(const std::string& input_name);

// Writes one input over the file of make_folder and returns its path.
const std::string& write_input(const std::uint8_t* data, std::size_t size);

// Runs `read`; an InputError is swallowed, every other exception (and every crash) is left to libFuzzer,
// which saves the input.
template <class Read>
void expecting_input_errors(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
    // The expected outcome for almost every input.
  }
}

// Runs `load` on the input written to the file of make_folder, expecting input errors.
template <class Load>
int load_input(const std::uint8_t* data, std::size_t size, Load&& load) {
  const std::string& path = write_input(data, size);
  expecting_input_errors([&] { load(path); });
  return 0;
}

}  // namespace blocksim::fuzz
