#pragma once
// Parameter schema (what a block type accepts) and the evaluated parameters a block is built from.
#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "blocks/framework/value.hpp"

namespace blocksim {

// "block 'NAME': ", the prefix of a block's own error messages.
inline std::string block_prefix(const std::string& block_name) {
  return "block '" + block_name + "': ";
}

enum class ParamType {
  Real,        // one number
  Integer,     // one whole number
  Bool,        // true/false (also 1/0)
  Vector,      // a number or a list of numbers
  Matrix,      // a number, a list (one row) or a list of lists
  String,      // text
  StringList,  // a list of texts (or one text)
  Path,        // a file path, relative to the diagram file that names it
};
const char* to_string(ParamType t);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  // Default as YAML text ("0", "[1, 2]", "'+-'"); empty with required=false means "absent unless given".
  std::string default_yaml;
  bool required = false;
  double lower = -std::numeric_limits<double>::infinity();  // checked on every number of the value
  double upper = std::numeric_limits<double>::infinity();
  std::string doc;

  // Bounds on a schema entry made by param() or required_param(): param(…).at_least(0).
  ParamSpec at_least(double lo) const { return within(lo, upper); }
  ParamSpec at_most(double hi) const { return within(lower, hi); }
  ParamSpec within(double lo, double hi) const {
    ParamSpec out = *this;
    out.lower = lo, out.upper = hi;
    return out;
  }
};

// A schema entry with a default (YAML text; "" = absent unless given): param("x0", ParamType::Vector, "0",
// "initial state").
inline ParamSpec param(std::string name, ParamType type, std::string default_yaml, std::string doc) {
  return {
      .name = std::move(name), .type = type, .default_yaml = std::move(default_yaml), .doc = std::move(doc)};
}
// A schema entry the user must give.
inline ParamSpec required_param(std::string name, ParamType type, std::string doc) {
  return {.name = std::move(name), .type = type, .default_yaml = "", .required = true, .doc = std::move(doc)};
}

// Files a block loads (robot models, ...) are parsed once per Diagram and shared read-only between runs
// and threads. Keys are canonical paths plus whatever variant the loader folds in.
class ResourceCache {
 public:
  template <class T>
  std::shared_ptr<const T> get_or_load(const std::string& key,
                                       const std::function<std::shared_ptr<const T>()>& load) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = items_.find(key);
    if (it != items_.end()) return std::static_pointer_cast<const T>(it->second);
    auto item = load();
    items_.emplace(key, item);
    return item;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const void>> items_;
};

// The evaluated parameters of one block instance. Getters throw InputError at the value's location when the
// value has the wrong shape; fail() lets a block report its own checks the same way.
class Params {
 public:
  Params(std::string block_name, SourceLoc block_loc, std::string base_dir, ResourceCache* cache)
      : block_name_(std::move(block_name)),
        block_loc_(std::move(block_loc)),
        base_dir_(std::move(base_dir)),
        cache_(cache) {}

  void set(const std::string& name, Value v) { values_[name] = std::move(v); }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const Value& value(const std::string& name) const;

  double real(const std::string& name) const;
  int integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  Eigen::VectorXd vector(const std::string& name) const;  // a scalar gives a vector of size 1
  Eigen::MatrixXd matrix(const std::string& name) const;  // a scalar gives 1x1, a list gives one row
  const std::string& string(const std::string& name) const;
  std::vector<std::string> strings(const std::string& name) const;
  std::string path(const std::string& name) const;  // resolved against the diagram file's folder

  [[noreturn]] void fail(const std::string& name, const std::string& message) const;  // at the parameter
  [[noreturn]] void fail_block(const std::string& message) const;                     // at the block

  const std::string& block_name() const { return block_name_; }
  std::string block_prefix() const { return blocksim::block_prefix(block_name_); }  // "block 'NAME': "
  const SourceLoc& block_loc() const { return block_loc_; }
  const SourceLoc& loc(const std::string& name) const;
  const std::string& base_dir() const { return base_dir_; }
  ResourceCache& cache() const;

  // Values of the diagram parameters in scope (for blocks whose expressions may name them: `function`).
  const std::map<std::string, double>& diagram_parameters() const { return scope_; }
  void set_diagram_parameters(std::map<std::string, double> scope) { scope_ = std::move(scope); }

 private:
  std::map<std::string, double> scope_;
  std::string block_name_;
  SourceLoc block_loc_;
  std::string base_dir_;
  ResourceCache* cache_;
  std::map<std::string, Value> values_;
};

}  // namespace blocksim
