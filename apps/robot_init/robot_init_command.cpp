#include "robot_init_command.hpp"

#include <cmath>
#include <cstdio>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>
#include <dwmpc/model/mjcf_writer.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/robot_data.hpp>
#include <dwmpc/mujoco/mjcf_validation.hpp>
#include <filesystem>
#include <fstream>
#include <memory>

#include "init_files.hpp"

namespace dwmpc::app {

namespace {

namespace fs = std::filesystem;

struct InitArgs {
  std::string urdf, srdf, pose, out;
  std::vector<std::string> feet;
  bool force = false;
};

/// A URDF effort that limits nothing: missing (the loader's 1e20), zero, or a placeholder.
bool placeholderEffort(double effort) { return !(effort > 0.0) || effort >= 1e4; }

/// Three times the torque that holds the standing pose, each leg carrying an equal share.
std::map<int, double> guessTorques(const RobotModel& model, const RobotAnatomy& anatomy, const VecX& q) {
  std::map<int, double> guesses;
  RobotData data(model);
  const VecX zero = VecX::Zero(model.nv);
  VecX tau = bias(model, data, q, zero).tail(model.nj);
  forwardKinematics(model, data, q);
  MatX J(6, model.nv);
  const double share = model.totalMass() * 9.81 / static_cast<double>(anatomy.legs().size());
  for (const Limb* leg : anatomy.legs()) {
    frameJacobian(model, data, model.frameId(leg->foot), J);
    tau -= share * J.row(2).tail(model.nj).transpose();
  }
  for (int j = 0; j < model.nj; ++j) {
    const Body& b = model.bodies[model.dof_body[model.nbase_v + j]];
    if (placeholderEffort(b.effort)) guesses[j] = std::max(1.0, std::ceil(3.0 * std::abs(tau[j])));
  }
  return guesses;
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream f(path);
  if (!f) throw ModelError("robot init: cannot write '" + path.string() + "'");
  f << text;
}

std::string mm(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f mm", 1e3 * x);
  return s;
}

void runInit(const InitArgs& args) {
  const RobotModel model = loadUrdf(args.urdf);
  const auto shapes = collisionShapes(args.urdf);
  const double first_guess = 0.02;
  const RobotAnatomy at_zero = findAnatomy(model, clampedNeutral(model), shapes, args.feet, first_guess);
  StandingPose pose = args.srdf.empty() ? computedPose(model, at_zero) : srdfPose(model, args.srdf, args.pose);
  VecX q = clampedNeutral(model);
  q.tail(model.nj) = pose.joints;
  std::vector<std::string> feet;
  for (const Limb* l : at_zero.legs()) feet.push_back(l->foot);
  RobotAnatomy anatomy = findAnatomy(model, q, shapes, feet, first_guess);
  std::vector<std::string> guessed;
  for (Limb& l : anatomy.limbs)
    if (l.leg && l.sphere.guessed) {
      l.sphere.radius = std::clamp(0.05 * legReach(model, l), 0.005, 0.05);
      guessed.push_back("foot " + l.foot + ": " + l.sphere.from + " (" + mm(l.sphere.radius) + ", 5 % of the leg)");
    }

  RobotInitPlan plan;
  plan.model = &model;
  plan.urdf_source = args.urdf;
  plan.anatomy = anatomy;
  plan.pose = pose;
  RobotData data(model);
  forwardKinematics(model, data, q);
  double lo = 1e9, hi = -1e9;
  for (const Limb* l : anatomy.legs()) {
    const Transform T = framePlacement(model, data, model.frameId(l->foot));
    const double g = T.p.z() - (T.act(l->sphere.centre).z() - l->sphere.radius);
    lo = std::min(lo, g);
    hi = std::max(hi, g);
    plan.standing_height = std::max(plan.standing_height, footDepth(model, q, l->foot, l->sphere));
  }
  plan.ground_height = 0.5 * (lo + hi);
  if (hi - lo > 2e-3)
    guessed.push_back("the feet stand at different heights over their spheres (" + mm(lo) + " to " + mm(hi) +
                      "): ground_height is their mean");
  plan.guessed_torque = guessTorques(model, anatomy, q);
  for (const auto& [j, t] : plan.guessed_torque)
    guessed.push_back("torque limit of " + model.jointNames()[j] + ": " + std::to_string(static_cast<int>(t)) +
                      " Nm (the URDF has no usable effort)");
  if (args.srdf.empty()) guessed.push_back("standing pose: " + pose.from + " (no --srdf)");
  for (const auto& n : pose.notes) guessed.push_back(n);

  const fs::path out = args.out.empty() ? fs::path(model.name) : fs::path(args.out);
  fs::create_directories(out);
  plan.urdf = fs::relative(fs::weakly_canonical(args.urdf), fs::weakly_canonical(out)).string();
  const std::string mjcf_name = model.name + ".xml";
  std::map<std::string, std::string> files = initFiles(plan, mjcf_name);
  MjcfOptions mjcf;
  for (const Limb* l : anatomy.legs()) mjcf.foot_spheres[l->foot] = l->sphere;
  files[mjcf_name] = mjcfFromUrdf(args.urdf, mjcf);
  if (const std::string refusal = mujocoRefusal(files[mjcf_name]); !refusal.empty())
    throw ModelError(args.urdf + ": MuJoCo refuses the MJCF written from it (nothing written): " + refusal);
  if (!args.force)
    for (const auto& [name, text] : files)
      if (fs::exists(out / name))
        throw ModelError("robot init: " + (out / name).string() + " exists (nothing written); --force overwrites");
  for (const auto& [name, text] : files) writeFile(out / name, text);

  std::printf("robot %s: %.2f kg, %d joints, %zu legs, standing %.3f m high\n", model.name.c_str(),
              model.totalMass(), model.nj, anatomy.legs().size(), plan.standing_height);
  std::printf("found\n");
  for (const Limb& l : anatomy.limbs) {
    if (l.leg)
      std::printf("  leg %-10s %-3s %zu joints, foot %s: sphere %s at (%.3f, %.3f, %.3f) from its %s\n",
                  l.name.c_str(), l.role.c_str(), l.joints.size(), l.foot.c_str(), mm(l.sphere.radius).c_str(),
                  l.sphere.centre.x(), l.sphere.centre.y(), l.sphere.centre.z(),
                  l.sphere.guessed ? "guess" : l.sphere.from.c_str());
    else
      std::printf("  limb %-9s     %zu joints (no foot on the ground: own subsystem, no contacts)\n",
                  l.name.c_str(), l.joints.size());
  }
  std::printf("  standing pose: %s\n  ground height of the contact frames: %s\n", pose.from.c_str(),
              mm(plan.ground_height).c_str());
  std::printf("guessed%s\n", guessed.empty() ? ": nothing" : "");
  for (const auto& g : guessed) std::printf("  %s\n", g.c_str());
  std::printf("wrote %s:", out.string().c_str());
  for (const auto& [name, text] : files) std::printf(" %s", name.c_str());
  std::printf("\nnext   dwmpc sim --scenario %s --out %s\n", (out / "trot_push.toml").string().c_str(),
              (out / "sim").string().c_str());
}

}  // namespace

void addRobotCommands(CLI::App& app) {
  CLI::App* robot = app.add_subcommand("robot", "Set up a new robot");
  robot->require_subcommand(1);
  auto args = std::make_shared<InitArgs>();
  CLI::App* init = robot->add_subcommand(
      "init",
      "From a URDF (and its SRDF): the MJCF, a trotting problem, the splits and a closed-loop scenario with "
      "pushes, each commented; prints what it found and what it guessed");
  init->add_option("urdf", args->urdf, "URDF file")->required()->check(CLI::ExistingFile);
  init->add_option("--srdf", args->srdf, "SRDF with the standing pose (<group_state>)")->check(CLI::ExistingFile);
  init->add_option("--pose", args->pose, "The SRDF group_state to stand in (default: 'standing', else the first)");
  init->add_option("--feet", args->feet, "Foot links (default: each limb's lowest leaf link)")->delimiter(',');
  init->add_option("--out", args->out, "Output folder (default: the robot's name)");
  init->add_flag("--force", args->force, "Overwrite files already in the folder");
  init->callback([args] {
    if (!args->pose.empty() && args->srdf.empty()) throw CLI::ValidationError("--pose", "needs --srdf");
    runInit(*args);
  });
}

}  // namespace dwmpc::app
