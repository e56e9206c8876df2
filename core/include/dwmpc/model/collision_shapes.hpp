#pragma once
// A URDF's collision geometry, as far as the contact model needs it: which shapes a link
// has and where, and the contact sphere of a foot (the sphere MuJoCo gets and the point
// the OCP holds on the ground). A mesh counts by its vertices where its file is found and
// read (dwmpc/model/mesh_vertices.hpp); otherwise a foot with only a mesh gets a stated
// guess.

#include <dwmpc/model/spatial.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <map>
#include <string>
#include <vector>

namespace dwmpc {

struct CollisionShape {
  enum class Kind { Sphere, Box, Cylinder, Mesh };
  Kind kind = Kind::Sphere;
  Transform origin;            // in the link frame (after the loader merged no frames: URDF link)
  Vec3 size = Vec3::Zero();    // sphere: (r, 0, 0); box: half extents; cylinder: (r, half length, 0)
  std::string mesh;            // the mesh's file name as the URDF gives it
  std::string mesh_file;       // where it was found ("" : not found)
  std::string mesh_problem;    // why its vertices are not used, if they are not
  std::vector<Vec3> vertices;  // meshes: scaled, in the shape's frame (empty: not read)
};

/// Every link's <collision> shapes, by link name; meshes' files looked up as
/// resolveMeshPath does. Throws ModelError like loadUrdf.
std::map<std::string, std::vector<CollisionShape>> collisionShapes(
    const std::string& urdf_path, const UrdfOptions& options = {},
    const std::vector<std::string>& package_paths = {});

/// The sphere that stands for a foot in contact, in the foot link's frame.
struct ContactSphere {
  double radius = 0.0;
  Vec3 centre = Vec3::Zero();
  std::string from;      // "sphere", "box", "cylinder", or why it is a guess
  bool guessed = false;  // no usable collision shape: radius and centre are a guess
};

/// The contact sphere of the link's shape that reaches lowest when the link has the world
/// orientation R (world from link): a sphere as it is; a cylinder's or a box's lowest
/// rim point, or a mesh's lowest vertex, as the bottom of a sphere of the shape's smallest
/// half width. No shape but unread meshes: a sphere of guess_radius at the link's origin,
/// marked guessed.
ContactSphere lowestContactSphere(const std::vector<CollisionShape>& shapes, const Mat3& R,
                                  double guess_radius);

/// The lowest point of the shape below the link frame's origin along world z (metres,
/// positive downwards), for a link with world orientation R.
double depthBelowOrigin(const CollisionShape& shape, const Mat3& R);

}  // namespace dwmpc

namespace dwmpc {

class RobotModel;
/// lowestContactSphere for each foot link with the orientation it has at configuration q.
std::map<std::string, ContactSphere> footContactSpheres(
    const RobotModel& model, const VecX& q, const std::map<std::string, std::vector<CollisionShape>>& shapes,
    const std::vector<std::string>& feet, double guess_radius);

}  // namespace dwmpc
