#include "blocks/robot/robot_model_param.hpp"

#include <filesystem>

#include "codegen/generated_models.hpp"
#include "robot/robot_file.hpp"
#include "robot/variant.hpp"
#include "util/input_error.hpp"

namespace blocksim {

namespace fs = std::filesystem;

std::vector<ParamSpec> robot_model_params(const std::string& model_param, const std::string& what,
                                          bool required, bool with_rigid, RobotModelRole role) {
  const bool plant = role == RobotModelRole::plant;
  const std::string in_model = plant                                ? ""
                               : role == RobotModelRole::controller ? " in the controller's model"
                                                                    : " in this block's model";
  ParamSpec model = param(model_param, ParamType::String, "",
                          what +
                              ": a path relative to the diagram, or a name (puma560) found next to it, in "
                              "robots/ or diagrams/robots/ of its folder or of one above it, or in "
                              "./diagrams/robots");
  model.required = required;
  std::vector<ParamSpec> out = {
      model,
      param("joints", ParamType::Integer, "",
            plant ? "driven joints n: the robot's first n, the others locked (default: all)"
            : role == RobotModelRole::controller
                ? "controlled joints n: the model's first n (default: the width of the wired inputs)"
                : "joints n: the model's first n (default: all, less those `locked` lists)")
          .within(1, robot::kMaxJoints),
      param("locked", ParamType::Vector, "0",
            "angles (rad) of the joints after the first n, locked" + in_model +
                " (one number for all, or one per locked joint)"),
      param("payload", ParamType::Real, "0",
            plant ? "point mass (kg) carried at the tool frame" : "point mass (kg) at the tool frame" + in_model)
          .at_least(0),
      param("mass_scale", ParamType::Real, "1",
            "multiplies the link masses and inertias (not the motors)" + in_model +
                (plant ? "" : " (model mismatch studies)"))
          .at_least(0),
  };
  if (with_rigid) {
    out.push_back(param("rigid", ParamType::Bool, "false",
                        "leave motor inertia and friction out of the controller's model"));
    out.push_back(
        param("friction_comp", ParamType::Real, "1",
              "multiplies the drive friction the controller compensates (0: none). On a real arm the Coulomb "
              "term switches on the sign of an estimated rate that is encoder noise at rest")
            .at_least(0));
  }
  return out;
}

int robot_model_joints(const Params& p) {
  return p.has("joints") ? p.integer("joints") : 0;
}

int robot_model_joints_or_all(const Params& p) {
  if (robot_model_joints(p) > 0) return robot_model_joints(p);
  // Loading the file reports what is wrong with it (not found, not a robot) at the parameter.
  const int all = load_full_robot_model(p, "model")->n;
  // `locked` with k > 1 angles locks the last k joints; one number applies to however many are locked.
  const int locked = static_cast<int>(p.vector("locked").size());
  const int n = locked > 1 ? all - locked : all;
  return n >= 1 ? n : 1;  // none left: loading the model with one joint says why `locked` does not fit
}

namespace {

std::string find_robot_file(const Params& p, const std::string& param, const std::string& name) {
  std::string found = robot::find_robot_file(name, p.base_dir());
  if (!found.empty()) return found;
  InputError err(p.loc(param),
                 "block '" + p.block_name() + "', parameter '" + param + "': no robot file '" + name + "'");
  const std::string guess = closest_match(fs::path(name).stem().string(), robot::known_robots(p.base_dir()));
  if (!guess.empty()) err.add_note("did you mean '" + guess + "'?");
  err.add_note(
      "looked next to the diagram, in robots/ and diagrams/robots/ of its folder and the folders "
      "above it, and in ./diagrams/robots");
  throw err;
}

std::string canonical_key(const std::string& file) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::path(file), ec);
  return ec ? file : canonical.string();
}

}  // namespace

std::shared_ptr<const robot::RobotModel> load_full_robot_model(const Params& p,
                                                               const std::string& model_param) {
  const std::string file = find_robot_file(p, model_param, p.string(model_param));
  // The full model, once per diagram, under its own key: several blocks of one diagram share it.
  return p.cache().get_or_load<robot::RobotModel>("robot:" + canonical_key(file), [&] {
    robot::RobotModel model = robot::load_robot(file);
    codegen::use_generated_dynamics(model);  // compiled dynamics when the build generated them for it
    return std::make_shared<const robot::RobotModel>(std::move(model));
  });
}

std::shared_ptr<const robot::RobotModel> load_robot_model(const Params& p, const std::string& model_param,
                                                          int n, double friction_scale) {
  const auto full = load_full_robot_model(p, model_param);
  const std::string file = find_robot_file(p, model_param, p.string(model_param));
  if (n > full->n) {
    p.fail_block("block '" + p.block_name() + "' controls " + std::to_string(n) + " joints but robot '" +
                 full->name + "' (" + file + ") has " + std::to_string(full->n));
  }
  robot::ModelVariant v;
  v.n = n;
  const int n_locked = full->n - n;
  const Eigen::VectorXd given = p.vector("locked");
  v.locked = robot::VectorJ::Zero(n_locked);
  if (given.size() == 1) {
    v.locked.setConstant(given(0));
  } else if (given.size() == n_locked) {
    v.locked = given;
  } else {
    p.fail("locked", "has " + std::to_string(given.size()) + " angles but " + std::to_string(n_locked) +
                         " joint(s) are locked (give 1 or " + std::to_string(n_locked) + ")");
  }
  v.payload = p.real("payload");
  v.mass_scale = p.real("mass_scale");
  v.rigid = p.has("rigid") && p.boolean("rigid");
  v.friction_scale = friction_scale * (p.has("friction_comp") ? p.real("friction_comp") : 1.0);
  return p.cache().get_or_load<robot::RobotModel>("variant:" + canonical_key(file) + "|" + v.key(), [&] {
    robot::RobotModel model = robot::make_variant(*full, v);
    codegen::use_generated_dynamics(model);
    return std::make_shared<const robot::RobotModel>(std::move(model));
  });
}

}  // namespace blocksim
