#pragma once
// Everything `dwmpc robot init` decides about a robot before it writes a file: the model,
// its limbs and feet, the standing pose, the ground height, guessed torque limits, and
// what it had to guess.

#include <memory>
#include <string>
#include <vector>

#include "init_files.hpp"

namespace dwmpc::app {

struct InitRequest {
  std::string urdf, srdf, pose;
  std::vector<std::string> feet;           // empty: found
  std::vector<std::string> package_paths;  // where package:// meshes are looked up
};

struct InitPlanResult {
  std::unique_ptr<RobotModel> model;
  RobotInitPlan plan;                // plan.model points into model; plan.urdf left to the caller
  std::vector<std::string> guessed;  // what was guessed, one line each
};

/// Throws ModelError naming the file for a model, SRDF or foot it cannot use.
InitPlanResult planRobotInit(const InitRequest& request);

/// "26.5 mm" for 0.0265.
std::string millimetres(double metres);

/// A URDF effort that limits nothing: missing (the loader's 1e20), zero, or a placeholder.
bool placeholderEffort(double effort);

}  // namespace dwmpc::app
