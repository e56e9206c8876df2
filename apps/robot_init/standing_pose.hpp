#pragma once
// The standing pose `dwmpc robot init` writes: an SRDF <group_state>, or one computed
// with every foot under its hip at 70 % of the leg's reach, the least-torque solution of
// the legs' inverse kinematics from a few bent-knee starts.

#include <string>
#include <vector>

#include "robot_anatomy.hpp"

namespace dwmpc::app {

struct StandingPose {
  VecX joints;                     // nj, within the joint limits
  std::string from;                // "SRDF group_state 'standing'" or how it was computed
  std::vector<std::string> notes;  // what was guessed or left at zero
};

/// The joints of the named SRDF posture (empty name: "standing" if there is one, else the
/// first). Joints the posture leaves out stay at zero clamped to their limits, with a note.
/// Throws ModelError naming the SRDF for a missing posture, a joint the model does not
/// have, or a value outside its limits.
StandingPose srdfPose(const RobotModel& model, const std::string& srdf_path, const std::string& name);

/// Feet under the hips: each leg's joints from damped least squares within the limits.
StandingPose computedPose(const RobotModel& model, const RobotAnatomy& anatomy);

/// The leg's reach: the lengths of its links from the hip joint to the foot, straightened.
double legReach(const RobotModel& model, const Limb& leg);

/// The base configuration of the model at zero joints clamped to the limits.
VecX clampedNeutral(const RobotModel& model);

}  // namespace dwmpc::app
