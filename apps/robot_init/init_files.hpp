#pragma once
// The files `dwmpc robot init` writes for a robot: the MJCF, a trotting problem, the
// splits and a closed-loop scenario with pushes, each commented for a person to edit.

#include <map>
#include <string>
#include <vector>

#include "robot_anatomy.hpp"
#include "standing_pose.hpp"

namespace dwmpc::app {

struct RobotInitPlan {
  const RobotModel* model = nullptr;
  std::string urdf;         // as the problem file names it (relative to the output folder)
  std::string urdf_source;  // as the user named it, for comments
  RobotAnatomy anatomy;
  StandingPose pose;
  double ground_height = 0.0;            // [m] the contact frames above the floor when standing
  double standing_height = 0.0;          // [m] the base above the floor
  std::map<int, double> guessed_torque;  // joints whose URDF effort is missing or a placeholder
};

/// File name -> text: the MJCF (<robot name>.xml, with the feet's contact spheres or sole
/// boxes, loaded by MuJoCo first: ModelError if it refuses it), per motion its problem
/// (trot.toml; walk.toml, step.toml, balance.toml for a biped on flat feet) and its scenario
/// (trot_push.toml, ...), the splits.
std::map<std::string, std::string> initFiles(const RobotInitPlan& plan);

/// A motion `robot init` writes a problem (NAME.toml) and a scenario (NAME_push.toml) for.
struct Motion {
  std::string name;      // "trot", "walk", "step" (in place), "balance" (standing)
  double speed = 0.0;    // [m/s] forward
  bool stepping = true;  // false: both feet down throughout
};
/// A biped on flat feet: walk, step and balance; any other robot: trot. The first is the main one.
std::vector<Motion> motionsFor(const RobotAnatomy& anatomy);
bool flatFootedBiped(const RobotAnatomy& anatomy);

/// What the written files cannot do for this robot, one sentence each (empty: nothing
/// known): printed by `dwmpc robot init` and written at the top of the scenario.
std::vector<std::string> unsupportedFor(const RobotInitPlan& plan);

/// The name of the scenario's default split file for this robot.
std::string defaultSplitFile(const RobotAnatomy& anatomy);

/// One weight scaled from the shipped 24.9 kg quadruped's by (24.9 kg / mass)^2.
double massScaledWeight(double shipped, double mass);
/// Gait timing for a standing height: the shipped 1.35 Hz and 0.10 m at 0.3 m and above;
/// lower robots step faster (as sqrt(g / h)) and lower (35 % of the height).
double stepFrequency(double standing_height);
double stepHeight(double standing_height);

}  // namespace dwmpc::app
