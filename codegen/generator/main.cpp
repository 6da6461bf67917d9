// blocksim_codegen OUT.cpp ROBOT_FILE...: writes the compiled dynamics of every listed robot file, for each
// joint count 1..n (the first n joints driven, the rest locked), as C++ into OUT.cpp. The build runs it on
// the shipped robot files (CMakeLists.txt); the file is written only when its text changes, so an unchanged
// robot file rebuilds nothing.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "codegen/generator/write_source.hpp"
#include "robot/loader.hpp"
#include "util/input_error.hpp"

namespace {

std::string identifier(const std::string& name) {
  std::string id;
  for (char ch : name) id += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "robot_" + id;
  return id;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace blocksim;
  if (argc < 3) {
    std::cerr << "usage: blocksim_codegen OUT.cpp ROBOT_FILE...\n";
    return 2;
  }
  std::vector<codegen::ModelToGenerate> models;
  std::set<std::string> ids;
  try {
    for (int a = 2; a < argc; ++a) {
      const robot::RobotModel full = robot::load_robot(argv[a]);
      const std::string file = std::filesystem::path(argv[a]).filename().string();
      std::string stem = identifier(full.name);
      while (ids.count(stem + "_1")) stem += "_";
      for (int n = 1; n <= full.n; ++n) {
        const robot::RobotModel model =
            n == full.n ? full : robot::reduced(full, n, robot::VectorJ::Zero(full.n - n));
        const std::string id = stem + "_" + std::to_string(n);
        ids.insert(id);
        models.push_back({id, full.name + " (" + file + "), " + std::to_string(n) + " joints", model});
      }
    }
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "blocksim_codegen: " << e.what() << "\n";
    return 1;
  }
  std::ostringstream text;
  codegen::write_source(text, models);
  const std::filesystem::path out = argv[1];
  {
    std::ifstream old(out);
    std::stringstream existing;
    existing << old.rdbuf();
    if (old && existing.str() == text.str()) return 0;
  }
  std::filesystem::create_directories(out.parent_path());
  std::ofstream os(out);
  os << text.str();
  return os ? 0 : 1;
}
