#pragma once
// A problem file (configs/problems/*.toml): the robot, the horizon, the gait and command
// that make the references, weights, limits and the solver. Paths are relative to the file.
//
//   [robot]    urdf, contacts, nominal_joints, ground_height; [robot.soles] the contacts that
//              are flat feet: FOOT = { length, width, centre } (dwmpc/model/foot_sole.hpp)
//   [horizon]  nodes, dt (a number, or one per interval)
//   [gait]     duty_factor, step_frequency, step_height, phase_offsets
//   [command]  base_velocity, yaw_rate, base_height, ramp_time (from standing to the velocity)
//   [weights]  any field of OcpWeights; [weights.joint_position_by_prefix] "arm_" = 1e3
//   [limits]   friction, max_normal_force, slip_tolerance, torque and velocity (a number
//              for every joint or a table by joint name or prefix, over the URDF's)
//   [solver]   backend, plugin_path, [solver.options] passed to the backend by name
//   [end_effector] frame, weight, path, size, period, pitch, axis
//   [stand_up] start, pitch, rise_time, lifted (contact names), lift_off, walk_start, walk_duty_factor,
//              walk_step_frequency, walk_step_height, walk_phase_offsets, upright_joints,
//              upright_base_height (the biped stand-up, dwmpc/ocp/stand_up.hpp)

#include <dwmpc/config/joint_overrides.hpp>
#include <dwmpc/model/foot_sole.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <dwmpc/ocp/end_effector_path.hpp>
#include <dwmpc/ocp/gait.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <dwmpc/solver/subsystem_solver.hpp>
#include <map>
#include <memory>

namespace dwmpc {

/// A joint posture in a problem file: a list in the model's joint order (depth first, as
/// `dwmpc model info` lists the joints), or a table by joint name or prefix (the longest
/// matching prefix wins), e.g. { FL_ = 0.8, FL_hip_joint = 0.2, FL_calf_joint = -1.8, ... }.
struct JointPosture {
  std::vector<double> ordered;
  std::vector<std::pair<std::string, double>> named;
  std::string where;  // "file: robot.nominal_joints", for messages
};

struct ProblemConfig {
  std::string file;
  std::string urdf;  // resolved against the file's folder
  // robot.contacts as written: the feet, each a point contact or a flat sole ...
  std::vector<std::string> feet;
  std::map<std::string, FootSole> soles;  // [robot.soles]: the feet that are flat
  // ... and the OCP's point contacts: a point foot's frame, a sole's four corners
  // ("<foot>:front_left", ...), foot after foot; contact_foot[k] is contact k's foot.
  // Gait offsets and lifted contacts are given per foot and held here per contact.
  std::vector<std::string> contacts;
  std::vector<int> contact_foot;
  JointPosture nominal_joints;  // resolved by buildProblem
  double ground_height = 0.0;
  std::vector<double> dt;
  GaitSettings gait;
  MotionCommand command;
  bool base_height_given = false;
  OcpWeights weights;
  std::map<std::string, double> joint_position_by_prefix;  // resolved by buildProblem
  OcpLimits limits;
  // [limits] torque / velocity: over the URDF's effort and velocity limits, by joint or
  // prefix (a URDF's placeholder efforts), applied to the model by buildProblem.
  std::vector<JointOverride> torque_limits, velocity_limits;
  std::string end_effector_frame;  // [end_effector]: empty, none
  TriangularSpiral end_effector_path;
  std::string backend = "sqp";
  std::vector<std::string> plugin_path;
  SolverOptions solver_options;
};

/// Throws ConfigError naming the file and the key for anything missing, mistyped, out
/// of range or unknown.
ProblemConfig loadProblemConfig(const std::string& path);

/// The robot, the OCP with its references and initial state (standing at the nominal
/// joints), and a constant initial guess.
struct BuiltProblem {
  std::unique_ptr<RobotModel> model;
  std::vector<int> contacts;
  std::unique_ptr<OcpProblem> ocp;
  OcpTrajectory initial_guess;
  MotionCommand command;  // the file's, with the standing height when it gives none
  int end_effector = -1;  // frame tracking end_effector_path (-1: none)
  TriangularSpiral end_effector_path;
  Vec3 end_effector_origin = Vec3::Zero();  // its world position at the standing start
};
BuiltProblem buildProblem(const ProblemConfig& config);

class TomlTable;
/// Every key of a TOML table as a solver option (bool, integer, number or string).
SolverOptions solverOptionsFrom(const TomlTable& table);

/// A solver comparison suite (configs/suites/*.toml): cases of a problem file (paths
/// relative to the suite), an optional horizon length override, backends, and options
/// per backend ([case.options.NAME]).
struct SuiteCase {
  std::string suite_file;  // for messages
  std::string problem;
  int nodes = 0;  // 0: the problem's own
  std::vector<std::string> backends;
  std::map<std::string, SolverOptions> options;
};
struct SuiteConfig {
  std::string file, name;
  std::vector<SuiteCase> cases;
};
SuiteConfig loadSuiteConfig(const std::string& path);

}  // namespace dwmpc
