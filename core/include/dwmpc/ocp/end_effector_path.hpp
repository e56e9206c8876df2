#pragma once
// End-effector paths in the world frame for the references (the paper's quadruped
// manipulator: a triangular spiral while trotting).

#include <dwmpc/ocp/ocp_types.hpp>

namespace dwmpc {

/// Around a triangle (side `size`) in the plane across `axis` once per `period`, advancing
/// `pitch` along the axis per loop: a helix with a triangular cross-section. at(0) = 0.
struct TriangularSpiral {
  double size = 0.1;          // [m]
  double period = 2.0;        // [s]
  double pitch = 0.0;         // [m] per loop
  Vec3 axis = Vec3::UnitX();  // world
  /// The offset from the start at time t [s].
  Vec3 at(double t) const;
};

/// Node k of refs tracks origin + path.at(t0 + sum of dt before k).
void setEndEffectorReferences(const TriangularSpiral& path, const Vec3& origin, double t0,
                              const std::vector<double>& dt, std::vector<NodeReference>& refs);

}  // namespace dwmpc
