#pragma once
// A block parameter after evaluation: numbers (scalar, vector or matrix) or text.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "util/input_error.hpp"

namespace blocksim {

struct Value {
  enum class Kind { Numbers, String, StringList };
  Kind kind = Kind::Numbers;
  // Numbers: a scalar is 1x1, a YAML list is a column (n x 1), a list of lists is a matrix (rows x cols).
  Eigen::MatrixXd numbers;
  bool is_matrix = false;  // written as a list of lists (so a 1x1 [[2]] is still a matrix)
  std::string text;
  std::vector<std::string> texts;
  SourceLoc loc;

  static Value scalar(double v, SourceLoc loc = {});
  static Value vector(const Eigen::VectorXd& v, SourceLoc loc = {});
  static Value matrix(const Eigen::MatrixXd& m, SourceLoc loc = {});
  static Value string(std::string s, SourceLoc loc = {});
  static Value strings(std::vector<std::string> s, SourceLoc loc = {});

  bool is_scalar() const { return kind == Kind::Numbers && numbers.size() == 1 && !is_matrix; }
  // Shortest round-trip text, YAML flow style: 2, [1, 2], [[1, 0], [0, 1]], "text".
  std::string to_yaml() const;
};

}  // namespace blocksim
