#include "blocks/framework/value.hpp"

#include "util/number_format.hpp"
#include "util/quoted.hpp"

namespace blocksim {

Value Value::scalar(double v, SourceLoc loc) {
  Value out;
  out.numbers = Eigen::MatrixXd::Constant(1, 1, v);
  out.loc = std::move(loc);
  return out;
}

Value Value::vector(const Eigen::VectorXd& v, SourceLoc loc) {
  Value out;
  out.numbers = v;
  out.loc = std::move(loc);
  return out;
}

Value Value::matrix(const Eigen::MatrixXd& m, SourceLoc loc) {
  Value out;
  out.numbers = m;
  out.is_matrix = true;
  out.loc = std::move(loc);
  return out;
}

Value Value::string(std::string s, SourceLoc loc) {
  Value out;
  out.kind = Kind::String;
  out.text = std::move(s);
  out.loc = std::move(loc);
  return out;
}

Value Value::strings(std::vector<std::string> s, SourceLoc loc) {
  Value out;
  out.kind = Kind::StringList;
  out.texts = std::move(s);
  out.loc = std::move(loc);
  return out;
}

std::string Value::to_yaml() const {
  switch (kind) {
    case Kind::String:
      return quoted(text);
    case Kind::StringList: {
      std::string s = "[";
      for (size_t i = 0; i < texts.size(); ++i) s += (i ? ", " : "") + quoted(texts[i]);
      return s + "]";
    }
    case Kind::Numbers:
      break;
  }
  if (is_scalar()) return format_number(numbers(0, 0));
  auto row = [&](Eigen::Index r) {
    std::string s = "[";
    for (Eigen::Index c = 0; c < numbers.cols(); ++c) s += (c ? ", " : "") + format_number(numbers(r, c));
    return s + "]";
  };
  if (!is_matrix) {
    std::string s = "[";
    for (Eigen::Index i = 0; i < numbers.size(); ++i) s += (i ? ", " : "") + format_number(numbers(i));
    return s + "]";
  }
  std::string s = "[";
  for (Eigen::Index r = 0; r < numbers.rows(); ++r) s += (r ? ", " : "") + row(r);
  return s + "]";
}

}  // namespace blocksim
