#pragma once
// The MuJoCo 2.2 simulation of a robot whose MJCF was generated from its URDF
// (mjcf_writer.hpp): state and torques in dwmpc's order (joints matched by name), an
// external force on the trunk, physics at the MJCF's timestep.

#include <dwmpc/model/robot_model.hpp>
#include <memory>
#include <string>

namespace dwmpc {

class Simulator {
 public:
  /// Throws ModelError naming the file when the MJCF does not load or lacks a joint,
  /// actuator or foot geom of the model.
  Simulator(const RobotModel& model, const std::string& mjcf_path, const std::vector<std::string>& feet);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  double timestep() const;
  double time() const;
  void setState(const VecX& q, const VecX& v);
  void state(VecX& q, VecX& v) const;
  /// Joint torques (nj, dwmpc order), clipped to the actuators' ranges by MuJoCo.
  void setJointTorques(const VecX& tau);
  /// The joint torques MuJoCo applied in the last step (after its clamping), dwmpc order.
  VecX appliedJointTorques() const;
  /// Per joint: the torque range of its motor (gear times the control range; +-inf where
  /// the MJCF leaves it unlimited).
  void torqueRange(VecX& lower, VecX& upper) const;
  /// The joint-space inertia matrix (nv x nv, dwmpc order) of the simulated model at its
  /// current state, armature included.
  MatX massMatrix() const;
  /// A force at the trunk's centre of mass, world frame, until changed.
  void setTrunkForce(const Vec3& force);
  void step();
  /// Empty while MuJoCo's state is sound; else why the simulation diverged (MuJoCo then
  /// resets the state rather than carry a non-finite one, so the state alone does not show it).
  std::string divergence() const;
  /// Per foot: touching the floor.
  std::vector<bool> footContacts() const;
  /// Per foot: the height of its sphere's or sole box's lowest point above the floor at the
  /// current state [m] (NaN for a foot geom of another shape).
  std::vector<double> footClearance() const;

 private:
  friend class OffscreenRenderer;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dwmpc
