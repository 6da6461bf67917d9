// The linear model's text forms and the operating-point file.
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "design/linearize.hpp"
#include "util/input_error.hpp"
#include "util/number_format.hpp"
#include "util/quoted.hpp"

namespace blocksim::design {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string yaml_matrix(const Eigen::MatrixXd& m) {
  std::string s;
  for (long r = 0; r < m.rows(); ++r) {
    s += "    - [";
    for (long c = 0; c < m.cols(); ++c) s += (c ? ", " : "") + num(m(r, c));
    s += "]\n";
  }
  return s;
}

std::string names(const std::vector<std::string>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quoted(v[i]);
  return s + "]";
}

std::string text_matrix(const Eigen::MatrixXd& m, bool numpy) {
  std::string s = numpy ? "np.array([" : "[";
  for (long r = 0; r < m.rows(); ++r) {
    s += numpy ? (r ? ", [" : "[") : (r ? "; " : "");
    for (long c = 0; c < m.cols(); ++c) s += (c ? ", " : "") + num(m(r, c));
    if (numpy) s += "]";
  }
  if (numpy && m.cols() == 0) s = "np.zeros((" + std::to_string(m.rows()) + ", 0)";
  if (!numpy && (m.rows() == 0 || m.cols() == 0)) s = "zeros(" + std::to_string(m.rows()) + ", " + std::to_string(m.cols());
  return s + (numpy ? "])" : "]");
}

std::string text(const LinearModel& m, bool numpy) {
  const std::string c = numpy ? "# " : "% ";
  std::string s = c + "linearised at t=" + format_number(m.t) + " by " + m.method + " (" + m.method_note + ")\n";
  s += c + "states: ";
  for (const auto& n : m.states) s += n + " ";
  s += "\n" + c + "inputs: ";
  for (const auto& n : m.inputs) s += n + " ";
  s += "\n" + c + "outputs: ";
  for (const auto& n : m.outputs) s += n + " ";
  s += "\n";
  if (numpy && m.A.rows() == 0) {
    s += "A = np.zeros((0, 0))\nB = np.zeros((0, " + std::to_string(m.B.cols()) + "))\nC = np.zeros((" +
         std::to_string(m.C.rows()) + ", 0))\n";
  } else {
    s += "A = " + text_matrix(m.A, numpy) + (numpy ? "" : ";") + "\n";
    s += "B = " + text_matrix(m.B, numpy) + (numpy ? "" : ";") + "\n";
    s += "C = " + text_matrix(m.C, numpy) + (numpy ? "" : ";") + "\n";
  }
  s += "D = " + text_matrix(m.D, numpy) + (numpy ? "" : ";") + "\n";
  s += "Ts = " + num(m.sample_time) + (numpy ? "" : ";") + "  " + c + "0: continuous\n";
  return s;
}

std::vector<double> doubles(const YAML::Node& n, const std::string& file, const std::string& what) {
  std::vector<double> v;
  if (!n.IsSequence()) throw InputError({file, n.Mark().line + 1, n.Mark().column + 1}, what + " must be a list of numbers");
  for (const auto& e : n) {
    try {
      v.push_back(e.as<double>());
    } catch (const YAML::Exception&) {
      throw InputError({file, e.Mark().line + 1, e.Mark().column + 1}, what + ": '" + e.as<std::string>() + "' is not a number");
    }
  }
  return v;
}

}  // namespace

std::string to_yaml(const LinearModel& m) {
  std::string s = "# blocksim linearize: x' = A x + B u, y = C x + D u (sample_time > 0: x[k+1] = A x[k] + B u[k])\n";
  s += "t: " + num(m.t) + "\nsample_time: " + num(m.sample_time) + "\nmethod: " + quoted(m.method) +
       "\nmethod_note: " + quoted(m.method_note) + "\nevaluations: " + std::to_string(m.evaluations) + "\n";
  s += "states: " + names(m.states) + "\ninputs: " + names(m.inputs) + "\noutputs: " + names(m.outputs) + "\n";
  const auto mat = [&](const char* name, const Eigen::MatrixXd& x) {
    s += std::string(name) + ":" + (x.rows() == 0 || x.cols() == 0 ? " []\n" : "\n" + yaml_matrix(x));
  };
  mat("A", m.A), mat("B", m.B), mat("C", m.C), mat("D", m.D);
  return s;
}

std::string to_numpy(const LinearModel& m) { return "import numpy as np\n" + text(m, true); }
std::string to_matlab(const LinearModel& m) { return text(m, false); }

std::string to_yaml(const OperatingPoint& op) {
  std::string s = "# blocksim operating point (blocksim trim; linearize --op)\nt: " + num(op.t) + "\nstates:\n";
  const auto list = [&](const std::vector<double>& v) {
    std::string l = "[";
    for (size_t i = 0; i < v.size(); ++i) l += (i ? ", " : "") + num(v[i]);
    return l + "]";
  };
  for (const auto& [name, v] : op.states) s += "  " + quoted(name) + ": " + list(v) + "\n";
  if (op.states.empty()) s += "  {}\n";
  s += "signals:";
  s += op.signals.empty() ? " {}\n" : "\n";
  for (const auto& [name, v] : op.signals) s += "  " + quoted(name) + ": " + list(v) + "\n";
  return s;
}

OperatingPoint read_operating_point(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError({path, 0, 0}, "cannot read the operating point '" + path + "'");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError({path, e.mark.line + 1, e.mark.column + 1}, "operating point: " + e.msg);
  }
  if (!root.IsMap()) throw InputError({path, 1, 1}, "an operating point is a map with t, states and signals");
  OperatingPoint op;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const SourceLoc loc{path, kv.first.Mark().line + 1, kv.first.Mark().column + 1};
    if (key == "t") {
      op.t = kv.second.as<double>();
    } else if (key == "states" || key == "signals") {
      if (!kv.second.IsMap()) throw InputError(loc, key + " must be a map of name: [values]");
      for (const auto& e : kv.second) {
        const std::string name = e.first.as<std::string>();
        (key == "states" ? op.states : op.signals).emplace_back(name, doubles(e.second, path, key + " of '" + name + "'"));
      }
    } else {
      throw InputError(loc, "unknown key '" + key + "' in an operating point (t, states, signals)");
    }
  }
  return op;
}

}  // namespace blocksim::design
