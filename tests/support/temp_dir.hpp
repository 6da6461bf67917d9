#pragma once
// A fresh temporary folder per test, removed afterwards; write() puts a file in it, read_file() reads one
// back (csv_fields() splits a line of a CSV file read back). The one temporary-folder class of the tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace blocksim::testing {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : "blocksim";
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("blocksim_" + name + "_" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string path() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // `text` (an error message, say) with this folder's path and its '/' taken out of every file name in it,
  // so that it can be compared with a fixed expectation.
  std::string relative(std::string text) const {
    const std::string prefix = path() + "/";
    for (auto pos = text.find(prefix); pos != std::string::npos; pos = text.find(prefix)) {
      text.erase(pos, prefix.size());
    }
    return text;
  }

 private:
  std::filesystem::path path_;
};

// The whole of a file as bytes ("" if it cannot be read).
inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The comma-separated fields of one line of a CSV file blocksim wrote (it quotes nothing): "a,,b," gives
// "a", "", "b", "".
inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

}  // namespace blocksim::testing
