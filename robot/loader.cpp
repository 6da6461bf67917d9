#include "robot/loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>

#include "util/yaml_util.hpp"

namespace blocksim::robot {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTopKeys = {"name", "description", "convention", "gravity",
                                           "base", "tool",        "links",      "configurations"};
const std::vector<std::string> kLinkKeys = {"type", "a",    "alpha", "d",       "theta",         "offset",
                                            "qlim", "mass", "com",   "inertia", "lumped",        "Jm",
                                            "G",    "B",    "Tc",    "tau_max", "encoder_counts"};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& msg,
                         std::vector<std::string> notes = {}) const {
    const YAML::Mark m = at.Mark();
    // yaml-cpp marks are 0-based; a node without position (null) has line -1.
    throw InputError({file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0}, msg,
                     std::move(notes));
  }

  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                  const std::string& what) const {
    if (!map.IsMap()) fail(map, what + " must be a map");
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const std::string near = closest_match(key, allowed);
      std::vector<std::string> notes;
      if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
      fail(kv.first, "unknown key '" + key + "' in " + what, notes);
    }
  }

  // Text (a YAML scalar): a map or list here is a located error, not yaml-cpp's "bad conversion".
  std::string text(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be text");
    return n.Scalar();
  }

  // A plain number (the YAML scalar must be all number).
  double number(const YAML::Node& n, const std::string& what) const {
    double v = 0;
    if (!n.IsScalar() || !parse_number(n.Scalar(), v)) fail(n, what + ": expected a number");
    if (!std::isfinite(v)) fail(n, what + ": must be finite");
    return v;
  }

  // An angle in rad: a number, "<number>deg", or "[-][k*]pi[/m]" (pi/2, -pi/2, 3*pi/4, pi).
  double angle(const YAML::Node& n, const std::string& what) const {
    double v = 0;
    if (!n.IsScalar() || !parse_angle(n.Scalar(), v))
      fail(n, what + ": expected an angle (a number in rad, '90deg', or 'pi/2'-style)");
    if (!std::isfinite(v)) fail(n, what + ": must be finite");
    return v;
  }

  std::vector<double> list(const YAML::Node& n, const std::string& what, bool angles) const {
    if (n.IsScalar()) return {angles ? angle(n, what) : number(n, what)};
    if (!n.IsSequence()) fail(n, what + ": expected a list of numbers");
    std::vector<double> out;
    for (const auto& e : n) out.push_back(angles ? angle(e, what) : number(e, what));
    return out;
  }

  std::vector<double> list_of(const YAML::Node& n, size_t size, const std::string& what,
                              bool angles = false) const {
    auto v = list(n, what, angles);
    if (v.size() != size)
      fail(n, what + ": expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
    return v;
  }

  Pose pose(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 4) fail(n, what + ": expected a 4x4 matrix (list of 4 rows)");
    Pose T;
    for (int r = 0; r < 4; ++r) {
      const auto row = list_of(n[static_cast<size_t>(r)], 4, what + " row " + std::to_string(r + 1));
      for (int c = 0; c < 4; ++c) T(r, c) = row[static_cast<size_t>(c)];
    }
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0)
      fail(n, what + ": the upper-left 3x3 block is not a rotation matrix");
    if (T(3, 0) != 0 || T(3, 1) != 0 || T(3, 2) != 0 || T(3, 3) != 1)
      fail(n, what + ": last row must be 0 0 0 1");
    return T;
  }

  static bool parse_number(const std::string& s, double& v) {
    if (s.empty()) return false;
    // YAML's own spellings of the special values, so that they are reported as "must be finite".
    if (s == ".nan" || s == ".NaN" || s == ".NAN") return v = std::numeric_limits<double>::quiet_NaN(), true;
    if (s == ".inf" || s == ".Inf" || s == "+.inf") return v = std::numeric_limits<double>::infinity(), true;
    if (s == "-.inf" || s == "-.Inf") return v = -std::numeric_limits<double>::infinity(), true;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (*b == '+') ++b;
    const auto r = std::from_chars(b, e, v);
    return r.ec == std::errc() && r.ptr == e;
  }

  static bool parse_angle(std::string s, double& v) {
    s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
    if (parse_number(s, v)) return true;
    if (s.size() > 3 && s.compare(s.size() - 3, 3, "deg") == 0) {
      if (!parse_number(s.substr(0, s.size() - 3), v)) return false;
      v *= std::numbers::pi / 180.0;
      return true;
    }
    const size_t at = s.find("pi");
    if (at == std::string::npos) return false;
    std::string head = s.substr(0, at), tail = s.substr(at + 2);
    double k = 1;
    if (head == "-")
      k = -1;
    else if (head == "+" || head.empty())
      k = 1;
    else if (head.back() == '*') {
      if (!parse_number(head.substr(0, head.size() - 1), k)) return false;
    } else {
      return false;
    }
    double den = 1;
    if (!tail.empty()) {
      if (tail[0] != '/' || !parse_number(tail.substr(1), den) || den == 0) return false;
    }
    v = k * std::numbers::pi / den;
    return true;
  }

 private:
  std::string file_;
};

Eigen::Matrix3d read_inertia(const Reader& rd, const YAML::Node& n, const std::string& what) {
  Eigen::Matrix3d I;
  if (n.IsSequence() && n.size() > 0 && n[0].IsSequence()) {
    if (n.size() != 3) rd.fail(n, what + ": a 3x3 matrix needs 3 rows");
    for (int r = 0; r < 3; ++r) {
      const auto row = rd.list_of(n[static_cast<size_t>(r)], 3, what + " row " + std::to_string(r + 1));
      for (int c = 0; c < 3; ++c) I(r, c) = row[static_cast<size_t>(c)];
    }
    const double scale = std::max(1.0, I.cwiseAbs().maxCoeff());
    if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
      rd.fail(n, what + ": the matrix is not symmetric");
    return I;
  }
  const auto v = rd.list(n, what, false);
  if (v.size() == 3) {
    I = Eigen::Vector3d(v[0], v[1], v[2]).asDiagonal();
  } else if (v.size() == 6) {  // Robotics Toolbox order: Ixx Iyy Izz Ixy Iyz Ixz
    I << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
  } else {
    rd.fail(n, what + ": expected [Ixx, Iyy, Izz], [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] or a 3x3 matrix");
  }
  return I;
}

void check_inertia(const Reader& rd, const YAML::Node& at, const Eigen::Matrix3d& I, bool lumped,
                   const std::string& what) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d e = es.eigenvalues();  // ascending
  const double tol = 1e-12 * std::max(1e-9, e.cwiseAbs().maxCoeff());
  if (e[0] < -tol)
    rd.fail(at,
            what + ": inertia is not positive semi-definite (principal moment " + std::to_string(e[0]) + ")");
  if (!lumped && e[0] + e[1] < e[2] - tol) {
    std::ostringstream msg;
    msg << what << ": principal moments " << e[0] << ", " << e[1] << ", " << e[2]
        << " break the triangle inequality (no rigid body has them)";
    rd.fail(at, msg.str(), {"set 'lumped: true' on the link if this is an identified (lumped) inertia"});
  }
}

Link read_link(const Reader& rd, const YAML::Node& n, int index) {
  const std::string what = "link " + std::to_string(index + 1);
  rd.check_keys(n, kLinkKeys, what);
  Link l;
  if (n["type"]) {
    const std::string t = rd.text(n["type"], what + " type");
    if (t == "revolute")
      l.type = JointType::Revolute;
    else if (t == "prismatic")
      l.type = JointType::Prismatic;
    else
      rd.fail(n["type"], what + ": type must be 'revolute' or 'prismatic'");
  }
  if (n["a"]) l.a = rd.number(n["a"], what + " a");
  if (n["alpha"]) l.alpha = rd.angle(n["alpha"], what + " alpha");
  if (n["d"]) l.d = rd.number(n["d"], what + " d");
  if (n["theta"]) {
    if (l.type == JointType::Revolute)
      rd.fail(n["theta"], what + ": theta is the joint variable of a revolute joint; use 'offset'");
    l.theta = rd.angle(n["theta"], what + " theta");
  }
  const bool rev = l.type == JointType::Revolute;
  if (n["offset"])
    l.offset = rev ? rd.angle(n["offset"], what + " offset") : rd.number(n["offset"], what + " offset");
  if (n["qlim"]) {
    const auto q = rd.list_of(n["qlim"], 2, what + " qlim", rev);
    if (!(q[0] < q[1])) rd.fail(n["qlim"], what + ": qlim must be [lower, upper] with lower < upper");
    l.qmin = q[0], l.qmax = q[1];
  }
  if (n["mass"]) {
    l.mass = rd.number(n["mass"], what + " mass");
    if (l.mass < 0) rd.fail(n["mass"], what + ": mass must be >= 0");
  }
  if (n["com"]) {
    const auto c = rd.list_of(n["com"], 3, what + " com");
    l.com = Eigen::Vector3d(c[0], c[1], c[2]);
  }
  if (n["lumped"]) {
    if (!n["lumped"].IsScalar() || (n["lumped"].Scalar() != "true" && n["lumped"].Scalar() != "false"))
      rd.fail(n["lumped"], what + ": lumped must be true or false");
    l.lumped = n["lumped"].Scalar() == "true";
  }
  if (n["inertia"]) {
    l.inertia = read_inertia(rd, n["inertia"], what + " inertia");
    check_inertia(rd, n["inertia"], l.inertia, l.lumped, what);
  }
  if (n["Jm"]) {
    l.Jm = rd.number(n["Jm"], what + " Jm");
    if (l.Jm < 0) rd.fail(n["Jm"], what + ": motor inertia Jm must be >= 0");
  }
  if (n["G"]) {
    l.G = rd.number(n["G"], what + " G");
    if (l.G == 0) rd.fail(n["G"], what + ": gear ratio G must not be 0");
  }
  if (n["B"]) {
    l.B = rd.number(n["B"], what + " B");
    if (l.B < 0) rd.fail(n["B"], what + ": viscous friction B must be >= 0");
  }
  if (n["Tc"]) {
    const auto t = rd.list(n["Tc"], what + " Tc", false);
    if (t.size() == 1)
      l.tc_pos = std::abs(t[0]), l.tc_neg = -std::abs(t[0]);
    else if (t.size() == 2)
      l.tc_pos = t[0], l.tc_neg = t[1];
    else
      rd.fail(n["Tc"], what + ": Tc is one number or [Tc+, Tc-]");
    if (l.tc_pos < 0 || l.tc_neg > 0)
      rd.fail(n["Tc"], what + ": Coulomb friction must oppose motion: Tc+ >= 0 and Tc- <= 0");
  }
  if (n["tau_max"]) {
    l.tau_max = rd.number(n["tau_max"], what + " tau_max");
    if (!(l.tau_max > 0)) rd.fail(n["tau_max"], what + ": drive torque limit tau_max must be > 0");
  }
  if (n["encoder_counts"]) {
    const double c = rd.number(n["encoder_counts"], what + " encoder_counts");
    if (!(c >= 1) || c != std::floor(c) || c > 1e15)
      rd.fail(n["encoder_counts"],
              what + ": encoder_counts (counts per motor revolution) must be a whole number >= 1");
    l.encoder_counts = static_cast<long long>(c);
  }
  return l;
}

RobotModel parse(const YAML::Node& root, const Reader& rd, const std::string& file) {
  if (!root.IsMap()) rd.fail(root, "a robot file is a YAML map (name, convention, links, ...)");
  rd.check_keys(root, kTopKeys, "robot file");
  RobotModel m;
  m.name = root["name"] ? rd.text(root["name"], "name") : fs::path(file).stem().string();
  if (root["convention"]) {
    const std::string c = rd.text(root["convention"], "convention");
    if (c == "standard")
      m.convention = Convention::Standard;
    else if (c == "modified")
      m.convention = Convention::Modified;
    else
      rd.fail(root["convention"], "convention must be 'standard' or 'modified' (Craig)");
  }
  if (root["gravity"]) {
    const auto g = rd.list_of(root["gravity"], 3, "gravity");
    m.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  }
  if (root["base"]) m.base = rd.pose(root["base"], "base");
  if (root["tool"]) m.tool = rd.pose(root["tool"], "tool");
  const YAML::Node links = root["links"];
  if (!links) rd.fail(root, "missing 'links' (the DH table, one entry per joint)");
  if (!links.IsSequence() || links.size() == 0) rd.fail(links, "'links' must be a non-empty list");
  if (links.size() > static_cast<size_t>(kMaxJoints))
    rd.fail(links, "at most " + std::to_string(kMaxJoints) + " joints are supported, got " +
                       std::to_string(links.size()));
  m.n = static_cast<int>(links.size());
  for (int i = 0; i < m.n; ++i)
    m.links[static_cast<size_t>(i)] = read_link(rd, links[static_cast<size_t>(i)], i);
  if (root["configurations"]) {
    const YAML::Node cfg = root["configurations"];
    if (!cfg.IsMap()) rd.fail(cfg, "'configurations' must be a map of name: [q1, q2, ...]");
    for (const auto& kv : cfg) {
      const std::string name = kv.first.as<std::string>();
      const auto q = rd.list_of(kv.second, static_cast<size_t>(m.n), "configuration '" + name + "'", true);
      if (m.config(name)) rd.fail(kv.first, "configuration '" + name + "' given twice");
      m.configs.emplace_back(name, Eigen::Map<const Eigen::VectorXd>(q.data(), m.n));
    }
  }
  finalize(m);
  return m;
}

// `root` comes from load_yaml_file/load_yaml_text: the same checks as a diagram (tabs, UTF-8, duplicate keys,
// depth, size, a second document), with FILE:LINE:COL errors.
RobotModel parse_root(const YAML::Node& root, const std::string& file) {
  Reader rd(file);
  try {
    return parse(root, rd, file);
  } catch (const YAML::Exception& e) {  // e.g. a map where a string was expected
    throw InputError(
        {file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.mark.column >= 0 ? e.mark.column + 1 : 0}, e.msg);
  }
}

}  // namespace

RobotModel load_robot_yaml(const std::string& text, const std::string& file) {
  return parse_root(load_yaml_text(text, file), file);
}

RobotModel load_robot(const std::string& path) {
  return parse_root(load_yaml_file(path, "a robot file"), path);
}

std::string resolve_robot(const std::string& name_or_path, const std::vector<std::string>& search_dirs) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  // A bare name: look it up (with or without .yaml) in each folder.
  if (name_or_path.find('/') != std::string::npos) return "";
  const std::string file = name_or_path.ends_with(".yaml") ? name_or_path : name_or_path + ".yaml";
  for (const auto& dir : search_dirs) {
    const fs::path p = fs::path(dir) / file;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

std::vector<std::string> robot_names(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> robot_search_dirs(const std::string& start_dir, const std::string& exe_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  auto add = [&](const fs::path& p) {
    if (!fs::is_directory(p, ec)) return;
    const std::string s = p.lexically_normal().string();
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  };
  fs::path dir = fs::absolute(start_dir.empty() ? fs::path(".") : fs::path(start_dir), ec).lexically_normal();
  while (true) {
    add(dir / "robots");
    add(dir / "diagrams" / "robots");
    if (!dir.has_parent_path() || dir.parent_path() == dir) break;
    dir = dir.parent_path();
  }
  add(fs::current_path(ec) / "diagrams" / "robots");
  if (!exe_dir.empty()) add(fs::path(exe_dir) / ".." / ".." / "diagrams" / "robots");
  return out;
}

bool parse_angle(const std::string& text, double& out) {
  return Reader::parse_angle(text, out);
}

}  // namespace blocksim::robot
