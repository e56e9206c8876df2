#pragma once
// MJCF for MuJoCo generated from a URDF: MuJoCo's own URDF import makes a fixed base and
// reads meshes, so the simulator model is written here instead. One MuJoCo body per URDF
// link, fixed ones welded without a joint (so MuJoCo's dynamics check our merging of
// fixed joints independently; fusestatic stays off because MuJoCo's fusing loses about
// 1e-8 of precision), one site per link, a free joint on a floating root, and
// optionally a floor, foot contact spheres or sole boxes and torque motors with the URDF's limits, and
// visual-only geometry for pictures (capsules along the links, a box for the root, a
// checkered floor and a light: no mass, no contacts, so the dynamics do not change).

#include <dwmpc/model/collision_shapes.hpp>
#include <dwmpc/model/foot_sole.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <map>
#include <string>
#include <vector>

namespace dwmpc {

struct MjcfOptions {
  UrdfOptions urdf;
  bool floor = true;
  std::vector<std::string> foot_frames;  // links that get a contact sphere
  double foot_radius = 0.02;             // for the feet that foot_spheres does not list
  /// A foot's sphere with its centre in the link frame (e.g. from its collision geometry,
  /// lowestContactSphere), over foot_radius at the link origin.
  std::map<std::string, ContactSphere> foot_spheres;
  /// Flat feet: a box whose bottom face is the sole (its contact geom, instead of a sphere).
  std::map<std::string, FootSole> foot_soles;
  double foot_sole_thickness = 0.02;  // [m]
  double foot_friction = 1.0;
  bool motors = true;   // torque motors, ctrlrange = +-effort where the URDF gives one
  bool visuals = true;  // visual-only geometry for rendering (group 1, contype 0)
  double timestep = 0.001;
  /// Lower bounds MuJoCo puts on every body's mass and principal inertia (0: none).
  /// MuJoCo rejects massless moving links, which real URDFs often have between two
  /// joints; a tiny bound lets it load them at a negligible change of the dynamics.
  double min_body_mass = 0.0;
  double min_body_inertia = 0.0;
};

/// MJCF text for the URDF file at urdf_path. Throws ModelError like loadUrdf.
std::string mjcfFromUrdf(const std::string& urdf_path, const MjcfOptions& options = {});
std::string mjcfFromUrdfString(const std::string& xml, const std::string& source,
                               const MjcfOptions& options = {});
/// For a URDF the caller has already loaded (and so validated) with options.urdf: skips
/// the second load, and its warnings.
std::string mjcfFromLoadedUrdf(const std::string& urdf_path, const MjcfOptions& options, BaseType base);

}  // namespace dwmpc
