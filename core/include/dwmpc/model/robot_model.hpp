#pragma once
// The kinematic tree of a robot after fixed joints were merged: one body per moving
// joint plus the root. Joint coordinates follow MuJoCo's free-joint convention so that
// states map one-to-one onto the simulator:
//   q = (base position in world, base quaternion w x y z, joint positions...)
//   v = (base linear velocity in world, base angular velocity in the base frame, joint rates...)
// The base tangent space is R^3 x SO(3) with right (body-frame) perturbations.

#include <dwmpc/model/spatial.hpp>
#include <random>
#include <string>
#include <vector>

namespace dwmpc {

enum class BaseType { Floating, Fixed };
enum class JointType { Revolute, Prismatic };

struct Body {
  std::string name;        // URDF link that carries the joint (or the root link)
  int parent = -1;         // parent body, -1 for the root
  int subtree_end = 0;     // bodies [index, subtree_end) form this body's subtree
  std::string joint_name;  // empty for the root
  JointType joint_type = JointType::Revolute;
  Vec3 axis = Vec3::UnitZ();  // joint axis in the body frame, unit length
  Transform placement;        // body frame in the parent body frame at zero joint position
  double mass = 0.0;
  Vec3 com = Vec3::Zero();             // centre of mass in the body frame
  Mat3 inertia = Mat3::Zero();         // rotational inertia about the centre of mass, body frame
  int idx_q = -1, idx_v = -1;          // joint coordinate indices (-1 for the root)
  double lower = -1e20, upper = 1e20;  // position limits (+-1e20: unbounded)
  double effort = 1e20, velocity = 1e20;
};

/// A named point and orientation rigidly attached to a body (every URDF link is one).
struct Frame {
  std::string name;
  int body = 0;
  Transform placement;  // in the body frame
  bool leaf = false;    // the URDF link has no child link (feet, end effectors, ...)
};

class RobotModel {
 public:
  std::string name;
  std::string source;  // file the model was loaded from, for messages
  BaseType base = BaseType::Floating;
  std::vector<Body> bodies;  // pre-order depth first: parents before children
  std::vector<Frame> frames;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);

  int nq = 0, nv = 0;
  int nj = 0;       // moving joints = actuated coordinates
  int nbase_q = 0;  // 7 for a floating base, 0 for a fixed one
  int nbase_v = 0;  // 6 or 0

  // Per velocity coordinate: the body whose joint it belongs to, and the first
  // coordinate of that joint's group (the base splits into translation and rotation).
  std::vector<int> dof_body;
  std::vector<int> dof_group_start;

  /// Recomputes sizes and index tables after bodies were added; validates the tree.
  void finalize();

  int frameId(const std::string& frame_name) const;     // throws ModelError naming the frame
  int jointIndex(const std::string& joint_name) const;  // 0..nj-1, throws ModelError
  bool hasFrame(const std::string& frame_name) const;
  std::vector<std::string> jointNames() const;
  /// Indices (0..nj-1) of the joints whose name starts with one of the prefixes.
  std::vector<int> jointsWithPrefix(const std::vector<std::string>& prefixes) const;
  std::vector<std::string> frameNames() const;

  bool isAncestorOrSelf(int ancestor, int body) const {
    return body >= ancestor && body < bodies[ancestor].subtree_end;
  }

  double totalMass() const;
  VecX lowerLimits() const;
  VecX upperLimits() const;
  VecX effortLimits() const;
  VecX velocityLimits() const;  // [rad/s or m/s]; 1e20 where the URDF gives none

  /// Zero joints, identity base orientation, base at the origin.
  VecX neutral() const;
  /// q (+) v: the Lie-group integration of the tangent vector v.
  VecX integrate(const VecX& q, const VecX& v) const;
  /// The same into a preallocated out (nq); out may not alias q.
  void integrate(const VecX& q, const VecX& v, VecX& out) const;
  /// The tangent vector d with q0 (+) d = q1.
  VecX difference(const VecX& q0, const VecX& q1) const;
  /// The same into out (resized to nv once).
  void difference(const VecX& q0, const VecX& q1, VecX& out) const;
  /// Uniform joints within limits (within +-pi where unbounded), random unit quaternion,
  /// base position in a unit box.
  VecX randomConfiguration(std::mt19937& rng) const;
};

}  // namespace dwmpc
