// blocksim robot MODEL QUERY [--q ...] [--qd ...] [--qdd ...] [--tau ...] [--T 16 numbers] [--config lun]
// [--rigid] [--generic]: one-line queries of a robot model, Robotics Toolbox style. Output: one matrix row
// per line, comma-separated, shortest round-trip numbers, nothing else on stdout. Bad input: message on
// stderr, exit 2.
//
// MODEL is a robot file path, or a name looked up (robot_search_dirs) in ./robots, ./diagrams/robots and the
// same folders above the current directory, then next to the executable in ../../diagrams/robots (the source
// tree of build/bin/blocksim).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "apps/cli_common.hpp"
#include "apps/commands.hpp"
#include "codegen/generated_models.hpp"
#include "robot/robot.hpp"
#include "util/number_format.hpp"

namespace blocksim::apps {

namespace {

using namespace blocksim::robot;

const SourceLoc kCli{"<command line>", 0, 0};

struct RobotArgs {
  std::string model, query, q, qd, qdd, tau, config = "lun";
  std::vector<std::string> T;
  bool rigid = false;
  bool generic = false;
};

RobotModel load_model(const std::string& name) {
  const auto dirs = robot_search_dirs(".", exe_dir());
  const std::string path = resolve_robot(name, dirs);
  if (path.empty()) {
    std::vector<std::string> known;
    for (const auto& d : dirs)
      for (const auto& n : robot_names(d)) known.push_back(n);
    std::vector<std::string> notes;
    const std::string near = closest_match(name, known);
    if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
    std::string where;
    for (const auto& d : dirs) where += (where.empty() ? "" : ", ") + d;
    notes.push_back("looked for a file of that path, then for " + name +
                    ".yaml in: " + (where.empty() ? "(none)" : where));
    throw InputError(kCli, "no robot model '" + name + "'", notes);
  }
  return load_robot(path);
}

// "v,v,..." (numbers or angles like pi/2, 90deg) of exactly n values.
VectorJ parse_values(const std::string& option, const std::string& text, int n) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    double x = 0;
    if (!parse_angle(item, x) || !std::isfinite(x))
      throw InputError(kCli, option + ": '" + item + "' is not a number");
    v.push_back(x);
  }
  if (static_cast<int>(v.size()) != n)
    throw InputError(kCli, option + ": expected " + std::to_string(n) + " comma-separated values, got " +
                               std::to_string(v.size()));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}

// --q also takes a configuration name (qz, qn, ...). Empty: zeros when `required` is false.
VectorJ joint_values(const RobotModel& m, const std::string& option, const std::string& text, bool required) {
  if (text.empty()) {
    if (required) throw InputError(kCli, "this query needs " + option);
    return VectorJ::Zero(m.n);
  }
  if (option == "--q" && !text.empty() && std::isalpha(static_cast<unsigned char>(text[0])) &&
      text.find(',') == std::string::npos) {
    if (const VectorJ* q = m.config(text)) return *q;
    double x = 0;
    if (!parse_angle(text, x)) {  // "pi/2" alone is a value for a 1-joint model
      std::vector<std::string> notes;
      const std::string near = closest_match(text, m.config_names());
      if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
      throw InputError(kCli, "--q: model '" + m.name + "' has no configuration '" + text + "'", notes);
    }
  }
  return parse_values(option, text, m.n);
}

Pose parse_pose(const std::vector<std::string>& parts) {
  // The 16 numbers may come as separate arguments, one comma list, or a quoted space-separated list.
  std::string joined;
  for (const auto& p : parts) joined += p + ",";
  std::replace(joined.begin(), joined.end(), ' ', ',');
  std::vector<double> v;
  std::stringstream ss(joined);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    double x = 0;
    if (!parse_angle(item, x) || !std::isfinite(x))
      throw InputError(kCli, "--T: '" + item + "' is not a number");
    v.push_back(x);
  }
  if (v.size() != 16)
    throw InputError(kCli,
                     "--T: expected 16 numbers (a 4x4 matrix, row-major), got " + std::to_string(v.size()));
  Pose T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = v[static_cast<size_t>(4 * r + c)];
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0)
    throw InputError(kCli, "--T: the upper-left 3x3 block is not a rotation matrix");
  if (T(3, 0) != 0 || T(3, 1) != 0 || T(3, 2) != 0 || T(3, 3) != 1)
    throw InputError(kCli, "--T: the last row must be 0, 0, 0, 1");
  return T;
}

template <class M>
void print_rows(const M& a) {
  std::string out;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      if (c) out += ',';
      append_number(out, a(r, c));
    }
    out += '\n';
  }
  std::cout << out;
}

void print_row(const VectorJ& v) {
  print_rows(v.transpose());
}

int run(const RobotArgs& a) {
  RobotModel m = load_model(a.model);
  if (a.rigid) m = rigid_only(m);
  if (!a.generic) codegen::use_generated_dynamics(m);
  Workspace ws;
  const std::string& q = a.query;
  if (q == "fkine") {
    print_rows(fkine(m, joint_values(m, "--q", a.q, true)));
  } else if (q == "jacob0") {
    print_rows(jacob0(m, joint_values(m, "--q", a.q, true)));
  } else if (q == "inertia") {
    print_rows(inertia(m, ws, joint_values(m, "--q", a.q, true)));
  } else if (q == "gravload") {
    print_row(gravload(m, ws, joint_values(m, "--q", a.q, true)));
  } else if (q == "rne") {
    print_row(rne(m, ws, joint_values(m, "--q", a.q, true), joint_values(m, "--qd", a.qd, false),
                  joint_values(m, "--qdd", a.qdd, false)));
  } else if (q == "coriolis") {
    print_row(coriolis(m, ws, joint_values(m, "--q", a.q, true), joint_values(m, "--qd", a.qd, true)));
  } else if (q == "fdyn") {
    VectorJ qdd;
    if (!fdyn(m, ws, joint_values(m, "--q", a.q, true), joint_values(m, "--qd", a.qd, false),
              joint_values(m, "--tau", a.tau, false), qdd))
      throw InputError(kCli, "the inertia matrix of '" + m.name + "' is not positive definite at this q");
    print_row(qdd);
  } else if (q == "ikine") {
    if (a.T.empty()) throw InputError(kCli, "ikine needs --T (the target pose, 16 numbers row-major)");
    const Pose T = parse_pose(a.T);
    IkResult r;
    if (is_puma_like(m)) {
      PumaConfig cfg;
      if (!parse_puma_config(a.config, cfg))
        throw InputError(kCli, "--config: '" + a.config + "' uses letters other than l/r, u/d, n/f");
      r = ikine_puma(m, T, cfg);
    } else {  // numerical, from --q (default: zeros); position only for arms of fewer than 6 joints
      DlsOptions o;
      o.position_only = m.n < 6;
      r = ikine_dls(m, T, joint_values(m, "--q", a.q, false), o);
    }
    if (r.status != IkStatus::Ok) throw InputError(kCli, std::string("ikine: ") + r.message);
    print_row(r.q);
  } else {
    const std::vector<std::string> queries = {"fkine",    "ikine", "jacob0",   "inertia",
                                              "gravload", "rne",   "coriolis", "fdyn"};
    std::vector<std::string> notes;
    const std::string near = closest_match(q, queries);
    if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
    notes.push_back("queries: fkine, ikine, jacob0, inertia, gravload, rne, coriolis, fdyn");
    throw InputError(kCli, "unknown query '" + q + "'", notes);
  }
  return 0;
}

}  // namespace

void add_robot_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand("robot",
                                 "Query a robot model: fkine, ikine, jacob0, inertia, gravload, rne, "
                                 "coriolis, fdyn");
  auto a = std::make_shared<RobotArgs>();
  cmd->add_option("model", a->model, "Robot file, or a name in diagrams/robots (puma560, puma560_paper)")
      ->required();
  cmd->add_option("query", a->query, "fkine | ikine | jacob0 | inertia | gravload | rne | coriolis | fdyn")
      ->required();
  cmd->add_option("--q", a->q,
                  "Joint angles v,v,... (rad; pi/2 and 90deg also work) or a configuration name (qn)");
  cmd->add_option("--qd", a->qd, "Joint velocities v,v,... (default 0; coriolis needs them: C(q, 0) 0 is 0)");
  cmd->add_option("--qdd", a->qdd, "Joint accelerations v,v,... (default 0)");
  cmd->add_option("--tau", a->tau, "Joint torques v,v,... for fdyn (default 0)");
  cmd->add_option("--T", a->T, "Target pose for ikine: 16 numbers, row-major (commas or spaces)")
      ->expected(1, 16);
  cmd->add_option("--config", a->config, "ikine branch: l/r arm, u/d elbow, n/f wrist (default lun)");
  cmd->add_flag("--rigid", a->rigid, "Leave motor inertia and friction out");
  cmd->add_flag("--generic", a->generic,
                "Compute with the generic kernels even where the build compiled this robot's dynamics");
  cmd->callback([a, &status] { status = guarded([&] { return run(*a); }); });
}

}  // namespace blocksim::apps
