#pragma once
// Contact schedules and references from a gait and a commanded velocity: periodic gait
// phases per foot, base references integrated from the command, swing-foot trajectories
// from lift-off to a Raibert-style touchdown point with a sine step-height profile.

#include <dwmpc/model/robot_model.hpp>
#include <dwmpc/ocp/ocp_types.hpp>
#include <dwmpc/ocp/stand_up.hpp>

namespace dwmpc {

struct GaitSettings {
  double duty_factor = 0.65;          // stance fraction of the cycle; 1 means standing
  double step_frequency = 1.35;       // cycles per second
  double step_height = 0.10;          // [m]
  std::vector<double> phase_offsets;  // per contact, in cycles; empty: trot (FL RR 0, FR RL 0.5)
  StandUpSettings stand_up;           // off unless enabled: the biped stand-up schedule
};

struct MotionCommand {
  Vec3 base_velocity = Vec3::Zero();  // world frame
  double yaw_rate = 0.0;
  double base_height = 0.35;
  /// [s] > 0: the velocity reference rises linearly from zero to base_velocity over this
  /// time from the start of the motion (a first step from standing at full speed flings a
  /// light shank past its velocity limit).
  double ramp_time = 0.0;
};

struct ReferenceStart {
  double time = 0.0;                  // time of node 0 [s]
  Vec3 base_position = Vec3::Zero();  // where the base reference starts (z from the command)
  double yaw = 0.0;
  std::vector<Vec3> nominal_feet;  // per contact: foot position relative to the base
                                   // position, in a yaw-aligned frame, at the nominal pose
  double ground_height = 0.0;      // stance height of the foot frames
};

/// The robot at q (floating base): the base position and yaw, the feet relative to the
/// base, and their mean height as the ground.
ReferenceStart referenceStartAt(const RobotModel& model, const std::vector<int>& contact_frames,
                                const VecX& q, double time = 0.0);

/// The floating-base configuration with the given joints whose lowest contact frame sits
/// at ground_height, base level at the origin in x and y.
VecX standingConfiguration(const RobotModel& model, const std::vector<int>& contact_frames,
                           const VecX& joints, double ground_height);

/// True when contact c is in stance at time t.
bool inStance(const GaitSettings& gait, int c, double t);
/// True when contact c is lifted for good at time t (stand-up: no force, no swing target).
bool isLifted(const GaitSettings& gait, int c, double t);

/// N + 1 node references for node times t0, t0 + dt0, ...
std::vector<NodeReference> gaitReferences(const GaitSettings& gait, const MotionCommand& command,
                                          const ReferenceStart& start, const VecX& nominal_joints,
                                          const std::vector<double>& dt);
/// The same into refs, in the storage it has (an MPC tick: no allocation once the sizes
/// settle). Every field is set; the end-effector target is cleared.
void gaitReferences(const GaitSettings& gait, const MotionCommand& command, const ReferenceStart& start,
                    const VecX& nominal_joints, const std::vector<double>& dt,
                    std::vector<NodeReference>& refs);

}  // namespace dwmpc
