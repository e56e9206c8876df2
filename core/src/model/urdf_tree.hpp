#pragma once
// Private to core: the URDF parsed by urdfdom after the loader's clean-up (stray roots
// dropped, root chosen), shared by the model loader and the MJCF writer.

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <dwmpc/model/urdf_loader.hpp>

namespace dwmpc::detail {

struct UrdfTree {
  urdf::ModelInterfaceSharedPtr model;
  std::string source;
  std::vector<std::string> warnings;
};

std::string readTextFile(const std::string& path, const std::string& what);
UrdfTree parseUrdfTree(const std::string& xml, const std::string& source, const UrdfOptions& options);

Transform toTransform(const urdf::Pose& pose);
bool isMovingJoint(const urdf::Joint& joint);
/// Whether a moving joint is kept (true) or locked by the options.
bool isKeptJoint(const urdf::Joint& joint, const UrdfOptions& options);
/// The link's rotational inertia about its centre of mass, in the inertial frame. With
/// balance, principal moments violating A + B >= C are raised to A + B (MuJoCo's
/// balanceinertia rule), so that MuJoCo and dwmpc can share one realisable model.
/// The <inertia> entries as a symmetric matrix, as the file gives them.
Mat3 statedInertia(const urdf::Inertial& inertial);
Mat3 linkInertia(const urdf::Inertial& inertial, bool balance);
/// Principal moments (ascending) as the model takes them: negatives (round-off) as 0, and
/// with balance the largest at most the sum of the other two. The MJCF writer applies it
/// to its own principal axes, so that MuJoCo gets the moments the loader uses.
Vec3 realisableMoments(Vec3 moments, bool balance);

/// The joint's motion at position q (rotation or translation along its axis).
Transform jointMotion(const urdf::Joint& joint, double q);

}  // namespace dwmpc::detail
