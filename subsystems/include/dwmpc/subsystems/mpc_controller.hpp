#pragma once
// Receding-horizon MPC on the consensus engine (design-notes section 1): at every control
// tick, shift the last solution by the time since the previous tick, rebuild the gait
// references from the measured state, take one ADMM iteration (one Newton step per
// subsystem, in parallel), and hand the low level the first torques and the node-1 state.
// The centralised MPC is the same controller over the one-subsystem split.

#include <dwmpc/ocp/end_effector_path.hpp>
#include <dwmpc/ocp/gait.hpp>
#include <dwmpc/subsystems/consensus_engine.hpp>
#include <dwmpc/subsystems/joint_reference.hpp>

namespace dwmpc {

struct MpcCommand {
  VecX tau_ff;        // nj: torques of the current node
  VecX q_des, v_des;  // nj: joint positions and rates the joint loop tracks
};

struct MpcTick {
  ConsensusStatus status = ConsensusStatus::IterationTaken;
  std::string failure;
  double slowest_seconds = 0.0, wall_seconds = 0.0, residual = 0.0;
  double exchange_seconds = 0.0;          // of wall_seconds, between processes (ConsensusIteration)
  std::vector<double> node_residual;      // the last iteration's ||r_k||_2 per node (ConsensusIteration)
  double force_residual = 0.0;            // ... and of the shared contact forces [N]
  std::vector<double> subsystem_seconds;  // each subsystem's solve (CPU) over the tick
  double violation = 0.0;                 // largest local constraint violation after the tick's iterations
};

class MpcController {
 public:
  /// nominal: the references' start at the nominal standing pose (feet relative to the
  /// base, ground height); engine: over problems whose horizon is dt.
  MpcController(const RobotModel& model, ConsensusEngine& engine, GaitSettings gait, MotionCommand command,
                VecX nominal_joints, ReferenceStart nominal, std::vector<double> dt,
                int iterations_per_tick = 1);

  /// The first solve, before the clock runs: iterates the engine from a standing guess.
  ConsensusReport start(const VecX& q, const VecX& v, const OcpTrajectory& guess, int iterations);
  /// One control tick at time t with the measured state; the record stays valid until the
  /// next tick.
  const MpcTick& update(double t, const VecX& q, const VecX& v);
  const MpcCommand& command() const { return command_; }
  /// The plan at time t since the last tick: node k = (t - t_tick) / dt's torques (held per
  /// node, so a tick slower than the nodes still plays the plan as computed) and the joint
  /// state of setJointReference.
  const MpcCommand& commandAt(double t);
  /// [s] of the last tick (0 after start): the plan shifts forward from it.
  double lastTickTime() const { return last_time_; }
  void setJointReference(JointReference reference) { reference_ = reference; }
  const ConsensusEngine& engine() const { return engine_; }
  /// The references of the last tick (or of start()), node by node.
  const std::vector<NodeReference>& references() const { return references_; }
  void setCommand(const MotionCommand& command) { motion_ = command; }
  /// The end effector follows origin + path.at(t) (the problems name its frame).
  void setEndEffectorPath(const TriangularSpiral& path, const Vec3& origin) {
    ee_path_ = path;
    ee_origin_ = origin;
    tracks_ee_ = true;
  }

 private:
  void prepare(double t, const VecX& q, const VecX& v);
  /// Commanded to stand or step in place: the base reference starts over the stance feet
  /// (the nominal pose's offset), so that a push or a slow creep is undone; commanded to
  /// move, it starts where the base is and tracks the velocity.
  bool holdsPosition() const;
  Eigen::Vector2d baseOverStanceFeet(double t, double yaw) const;
  void extractCommand(int node);
  const RobotModel& model_;
  ConsensusEngine& engine_;
  GaitSettings gait_;
  MotionCommand motion_;
  VecX nominal_joints_;
  ReferenceStart nominal_;
  std::vector<double> dt_;
  int iterations_per_tick_;
  std::vector<int> contacts_;
  RobotData data_;
  std::vector<NodeReference> references_;  // the last tick's, rebuilt in place
  ReferenceStart start_;                   // the last tick's
  ConsensusReport report_;                 // the last iteration's
  MpcTick tick_;
  double last_time_ = 0.0, carried_ = 0.0;
  int command_node_ = 0;
  JointReference reference_ = JointReference::Interpolated;
  MpcCommand command_;
  TriangularSpiral ee_path_;
  Vec3 ee_origin_ = Vec3::Zero();
  bool tracks_ee_ = false;
};

}  // namespace dwmpc
