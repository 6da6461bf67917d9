#include "tests/fuzz/fuzz_folder.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace blocksim::fuzz {

namespace {

namespace fs = std::filesystem;

fs::path g_root;      // the private copy of diagrams/
std::string g_input;  // where each input is written

void remove_root() {
  std::error_code ec;
  fs::remove_all(g_root, ec);
}

}  // namespace

const std::string& make_folder(const std::string& input_name) {
  // One folder per process: parallel fuzzers (-jobs, other engineers' runs) never share an input file.
  std::string tmpl = (fs::temp_directory_path() / "blocksim_fuzz_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    std::perror("mkdtemp");
    std::abort();
  }
  g_root = tmpl;
  std::atexit(remove_root);
  const fs::path source(BLOCKSIM_SOURCE_DIR);
  fs::copy(source / "diagrams", g_root, fs::copy_options::recursive);
  fs::copy(source / "tests" / "fuzz" / "fixtures", g_root / "puma560", fs::copy_options::recursive);
  // The bad-input corpus's tune specs and studies (seeds) name ../sub/tune_target.yaml and the like.
  fs::copy(source / "tests" / "bad_inputs" / "sub", g_root / "sub", fs::copy_options::recursive);
  g_input = (g_root / "puma560" / input_name).string();
  return g_input;
}

const std::string& write_input(const std::uint8_t* data, std::size_t size) {
  std::ofstream out(g_input, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return g_input;
}

}  // namespace blocksim::fuzz
