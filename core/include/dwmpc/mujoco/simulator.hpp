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
  /// A force at the trunk's centre of mass, world frame, until changed.
  void setTrunkForce(const Vec3& force);
  void step();
  /// Per foot: touching the floor.
  std::vector<bool> footContacts() const;

 private:
  friend class OffscreenRenderer;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dwmpc
