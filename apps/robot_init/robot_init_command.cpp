#include "robot_init_command.hpp"

#include <cstdio>
#include <dwmpc/model/model_error.hpp>
#include <filesystem>
#include <fstream>
#include <memory>

#include "init_plan.hpp"

namespace dwmpc::app {

namespace {

namespace fs = std::filesystem;

struct InitArgs {
  std::string urdf, srdf, pose, out;
  std::vector<std::string> feet, package_paths;
  bool force = false;
};

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream f(path);
  if (!f) throw ModelError("robot init: cannot write '" + path.string() + "'");
  f << text;
}

void runInit(const InitArgs& args) {
  InitPlanResult planned = planRobotInit({args.urdf, args.srdf, args.pose, args.feet, args.package_paths});
  const RobotModel& model = *planned.model;
  RobotInitPlan& plan = planned.plan;
  const RobotAnatomy& anatomy = plan.anatomy;
  const StandingPose& pose = plan.pose;
  const std::vector<std::string>& guessed = planned.guessed;
  const fs::path out = args.out.empty() ? fs::path(model.name) : fs::path(args.out);
  fs::create_directories(out);
  plan.urdf = fs::relative(fs::weakly_canonical(args.urdf), fs::weakly_canonical(out)).string();
  const std::map<std::string, std::string> files = initFiles(plan);
  if (!args.force)
    for (const auto& [name, text] : files)
      if (fs::exists(out / name))
        throw ModelError("robot init: " + (out / name).string() +
                         " exists (nothing written); --force overwrites");
  for (const auto& [name, text] : files) writeFile(out / name, text);

  std::printf("robot %s: %.2f kg, %d joints, %zu legs, standing %.3f m high\n", model.name.c_str(),
              model.totalMass(), model.nj, anatomy.legs().size(), plan.standing_height);
  std::printf("found\n");
  for (const Limb& l : anatomy.limbs) {
    if (l.leg && l.flat)
      std::printf("  leg %-10s %-3s %zu joints, foot %s: flat sole %.3f x %.3f m at (%.3f, %.3f, %.3f)\n",
                  l.name.c_str(), l.role.c_str(), l.joints.size(), l.foot.c_str(), l.sole.length,
                  l.sole.width, l.sole.centre.x(), l.sole.centre.y(), l.sole.centre.z());
    else if (l.leg)
      std::printf("  leg %-10s %-3s %zu joints, foot %s: sphere %s at (%.3f, %.3f, %.3f) from its %s\n",
                  l.name.c_str(), l.role.c_str(), l.joints.size(), l.foot.c_str(),
                  millimetres(l.sphere.radius).c_str(), l.sphere.centre.x(), l.sphere.centre.y(),
                  l.sphere.centre.z(), l.sphere.guessed ? "guess" : l.sphere.from.c_str());
    else
      std::printf("  limb %-9s     %zu joints (no foot on the ground: own subsystem, no contacts)\n",
                  l.name.c_str(), l.joints.size());
  }
  std::printf("  standing pose: %s\n  ground height of the contact frames: %s\n", pose.from.c_str(),
              millimetres(plan.ground_height).c_str());
  std::printf("guessed%s\n", guessed.empty() ? ": nothing" : "");
  for (const auto& g : guessed) std::printf("  %s\n", g.c_str());
  for (const std::string& line : unsupportedFor(plan)) std::printf("not supported yet\n  %s\n", line.c_str());
  std::printf("wrote %s:", out.string().c_str());
  for (const auto& [name, text] : files) std::printf(" %s", name.c_str());
  std::printf("\nnext   dwmpc sim --scenario %s --out %s\n",
              (out / (motionsFor(anatomy).front().name + "_push.toml")).string().c_str(),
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
  init->add_option("--srdf", args->srdf, "SRDF with the standing pose (<group_state>)")
      ->check(CLI::ExistingFile);
  init->add_option("--pose", args->pose,
                   "The SRDF group_state to stand in (default: 'standing', else the first)");
  init->add_option("--feet", args->feet, "Foot links (default: each limb's lowest leaf link)")
      ->delimiter(',');
  init->add_option("--package-path", args->package_paths,
                   "Folder to look up package:// meshes in (repeatable; the URDF's folder and its "
                   "ancestors are searched first)");
  init->add_option("--out", args->out, "Output folder (default: the robot's name)");
  init->add_flag("--force", args->force, "Overwrite files already in the folder");
  init->callback([args] {
    if (!args->pose.empty() && args->srdf.empty()) throw CLI::ValidationError("--pose", "needs --srdf");
    runInit(*args);
  });
}

}  // namespace dwmpc::app
