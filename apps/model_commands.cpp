#include "model_commands.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/model/collision_shapes.hpp>
#include <dwmpc/model/mjcf_writer.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <dwmpc/mujoco/mjcf_validation.hpp>
#include <dwmpc/mujoco/model_check.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_checks.hpp"
#include "robot_init/robot_anatomy.hpp"
#include "robot_init/standing_pose.hpp"

namespace dwmpc::app {

namespace {

struct UrdfArgs {
  std::string path;
  std::string root;
  std::string base = "auto";
  std::vector<std::string> keep;
};

void addUrdfArgs(CLI::App* cmd, UrdfArgs& a) {
  cmd->add_option("urdf", a.path, "URDF file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--root", a.root, "Root link (default: the URDF's root)");
  cmd->add_option("--base", a.base, "Base type")->check(CLI::IsMember({"auto", "floating", "fixed"}));
  cmd->add_option("--joints", a.keep, "Moving joints to keep (default: all; the rest are locked at 0)")
      ->delimiter(',');
}

UrdfOptions toOptions(const UrdfArgs& a) {
  UrdfOptions o;
  o.root_link = a.root;
  o.base = a.base == "floating" ? BaseChoice::Floating
           : a.base == "fixed"  ? BaseChoice::Fixed
                                : BaseChoice::Auto;
  o.keep_joints = a.keep;
  return o;
}

std::string limit(double x) {
  if (std::abs(x) >= 1e19) return "inf";
  std::ostringstream s;
  s << x;
  return s.str();
}

void printInfo(const UrdfArgs& args) {
  const RobotModel model = loadUrdf(args.path, toOptions(args));
  std::printf("model %s (%s)\n", model.name.c_str(), model.source.c_str());
  std::printf("base: %s   nq = %d   nv = %d   joints = %d   bodies = %zu   total mass = %.4f kg\n",
              model.base == BaseType::Floating ? "floating" : "fixed", model.nq, model.nv, model.nj,
              model.bodies.size(), model.totalMass());
  std::printf("\n%-4s %-28s %-10s %-12s %-12s %-10s %-10s\n", "idx", "joint", "type", "lower", "upper",
              "effort", "velocity");
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    std::printf("%-4d %-28s %-10s %-12s %-12s %-10s %-10s\n", b.idx_v, b.joint_name.c_str(),
                b.joint_type == JointType::Revolute ? "revolute" : "prismatic", limit(b.lower).c_str(),
                limit(b.upper).c_str(), limit(b.effort).c_str(), limit(b.velocity).c_str());
  }
  std::printf("\n%-28s %-28s %s\n", "frame", "on body", "leaf");
  for (const auto& f : model.frames)
    std::printf("%-28s %-28s %s\n", f.name.c_str(), model.bodies[f.body].name.c_str(), f.leaf ? "yes" : "");
}

/// The feet `robot init` would find on a floating base; none (the check's own default)
/// when the robot has no legs.
std::vector<std::string> legFeet(const UrdfArgs& args) {
  const RobotModel model = loadUrdf(args.path, toOptions(args));
  if (model.base != BaseType::Floating) return {};
  try {
    // The anatomy is held by name: the legs point into it.
    const RobotAnatomy anatomy =
        findAnatomy(model, clampedNeutral(model), collisionShapes(args.path, toOptions(args)), {}, 0.02);
    std::vector<std::string> feet;
    for (const Limb* leg : anatomy.legs()) feet.push_back(leg->foot);
    return feet;
  } catch (const ModelError&) {
    return {};
  }
}

int runCheck(const UrdfArgs& args, ModelCheckOptions opts, bool json) {
  const ModelCheckResult r = checkModel(args.path, toOptions(args), opts);
  const bool ok = r.passed();
  if (json) {
    std::printf(
        "{\"urdf\": \"%s\", \"samples\": %d, \"nq\": %d, \"nv\": %d, \"mass_matrix\": %.3e, \"bias\": %.3e, "
        "\"jacobian\": %.3e, \"kinematics\": %.3e, \"step_dx\": %.3e, \"step_du\": %.3e, \"dynamics_bound\": "
        "%.1e, "
        "\"derivative_bound\": %.1e, \"passed\": %s}\n",
        args.path.c_str(), r.samples, r.nq, r.nv, r.mass_matrix, r.bias, r.jacobian, r.kinematics, r.step_dx,
        r.step_du, r.dynamics_bound, r.derivative_bound, ok ? "true" : "false");
  } else {
    std::string contacts;
    for (const auto& c : r.contact_frames) contacts += (contacts.empty() ? "" : ", ") + c;
    std::printf("model check of %s: %d samples, nq = %d, nv = %d, %zu contact frames (%s)\n",
                args.path.c_str(), r.samples, r.nq, r.nv, r.contact_frames.size(),
                contacts.empty() ? "none" : contacts.c_str());
    auto row = [](const char* what, double e, double bound, const char* against) {
      std::printf("  %-26s %10.3e  (bound %.0e, against %s)  %s\n", what, e, bound, against,
                  e <= bound ? "ok" : "FAIL");
    };
    row("mass matrix M", r.mass_matrix, r.dynamics_bound, "MuJoCo mj_fullM");
    row("bias b", r.bias, r.dynamics_bound, "MuJoCo qfrc_bias");
    row("frame Jacobians", r.jacobian, r.dynamics_bound, "MuJoCo mj_jac");
    row("frame placements", r.kinematics, r.dynamics_bound, "MuJoCo site_xpos/xmat");
    row("step d/dx", r.step_dx, r.derivative_bound, "central differences");
    row("step d/du", r.step_du, r.derivative_bound, "central differences");
    std::printf("%s\n", ok ? "PASSED" : "FAILED");
  }
  return ok ? 0 : 1;
}

void addInfoCommand(CLI::App* model) {
  auto info_args = std::make_shared<UrdfArgs>();
  CLI::App* info = model->add_subcommand("info", "Print coordinates, joints with limits, frames and mass");
  addUrdfArgs(info, *info_args);
  info->callback([info_args] { printInfo(*info_args); });
}

void addCheckCommand(CLI::App* model) {
  auto check_args = std::make_shared<UrdfArgs>();
  auto check_opts = std::make_shared<ModelCheckOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* check = model->add_subcommand(
      "check",
      "Compare M, b, frame Jacobians and placements with MuJoCo at random states, and the step "
      "derivatives with central finite differences; exits 1 when a bound is exceeded");
  addUrdfArgs(check, *check_args);
  check->add_option("--samples", check_opts->samples, "Random states")
      ->check(integerIn(1, 1000000))
      ->capture_default_str();
  check->add_option("--seed", check_opts->seed, "Random seed")->capture_default_str();
  auto problem = std::make_shared<std::string>();
  CLI::Option* contacts_option =
      check
          ->add_option("--contacts", check_opts->contact_frames,
                       "Contact frames for the step (default: the feet `robot init` finds on a legged "
                       "robot, else the leaf links at the chains' tips)")
          ->delimiter(',');
  check->add_option("--problem", *problem, "Take the contact frames from this problem file")
      ->check(CLI::ExistingFile)
      ->excludes(contacts_option);
  check->add_option("--derivative-samples", check_opts->derivative_samples,
                    "States at which derivatives are checked (default: all)");
  check->add_flag("--json", *json, "Print one JSON object");
  check->callback([check_args, check_opts, json, problem] {
    if (!problem->empty())
      check_opts->contact_frames = loadProblemConfig(*problem).feet;
    else if (check_opts->contact_frames.empty())
      check_opts->contact_frames = legFeet(*check_args);
    const int code = runCheck(*check_args, *check_opts, *json);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

void addMjcfCommand(CLI::App* model) {
  auto mjcf_args = std::make_shared<UrdfArgs>();
  auto mjcf_opts = std::make_shared<MjcfOptions>();
  auto out = std::make_shared<std::string>();
  CLI::App* mjcf =
      model->add_subcommand("mjcf", "Write the MuJoCo model: free joint, floor, foot spheres, motors");
  addUrdfArgs(mjcf, *mjcf_args);
  mjcf->add_option("-o,--output", *out, "Output file (default: standard output)");
  mjcf->add_option("--feet", mjcf_opts->foot_frames, "Links that get a contact sphere")->delimiter(',');
  CLI::Option* radius =
      mjcf->add_option("--foot-radius", mjcf_opts->foot_radius,
                       "Contact sphere radius [m] at the link origin (default: each foot's lowest collision "
                       "shape with its offset; 0.02 where a foot has none)")
          ->check(finiteIn(1e-4, 1.0, "metres"));
  auto package_paths = std::make_shared<std::vector<std::string>>();
  mjcf->add_option("--package-path", *package_paths, "Folder to look up package:// collision meshes in");
  mjcf->add_option("--friction", mjcf_opts->foot_friction, "Foot and floor friction")
      ->check(finiteIn(1e-3, 10.0))
      ->capture_default_str();
  mjcf->add_option("--timestep", mjcf_opts->timestep, "Physics time step [s]")
      ->check(finiteIn(1e-6, 0.1, "seconds"))
      ->capture_default_str();
  mjcf->callback([mjcf_args, mjcf_opts, out, radius, package_paths] {
    mjcf_opts->urdf = toOptions(*mjcf_args);
    if (radius->count() == 0 && !mjcf_opts->foot_frames.empty()) {
      const RobotModel model = loadUrdf(mjcf_args->path, mjcf_opts->urdf);
      mjcf_opts->foot_spheres = footContactSpheres(
          model, model.neutral(), collisionShapes(mjcf_args->path, mjcf_opts->urdf, *package_paths),
          mjcf_opts->foot_frames, mjcf_opts->foot_radius);
      for (const auto& [foot, sphere] : mjcf_opts->foot_spheres)
        spdlog::info("{}: contact sphere radius {:.4g} m at ({:.4g}, {:.4g}, {:.4g}) from its {}", foot,
                     sphere.radius, sphere.centre.x(), sphere.centre.y(), sphere.centre.z(), sphere.from);
    }
    const std::string text = mjcfFromUrdf(mjcf_args->path, *mjcf_opts);
    if (const std::string refusal = mujocoRefusal(text); !refusal.empty())
      throw ModelError(mjcf_args->path +
                       ": MuJoCo refuses the MJCF written from it (nothing written): " + refusal);
    if (out->empty()) {
      std::cout << text;
    } else {
      std::ofstream f(*out);
      if (!f) throw ModelError("cannot write '" + *out + "'");
      f << text;
    }
  });
}

}  // namespace

void addModelCommands(CLI::App& app) {
  CLI::App* model = app.add_subcommand("model", "Inspect and validate robot models");
  model->require_subcommand(1);
  addInfoCommand(model);
  addCheckCommand(model);
  addMjcfCommand(model);
}

}  // namespace dwmpc::app
