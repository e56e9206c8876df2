#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/model/collision_shapes.hpp>
#include <dwmpc/model/mesh_vertices.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/robot_data.hpp>
#include <limits>

#include "urdf_tree.hpp"

namespace dwmpc {

namespace {

/// The shape's lowest point along world z, relative to the link origin, in world axes.
Vec3 lowestPoint(const CollisionShape& s, const Mat3& R) {
  const Vec3 centre = R * s.origin.p;
  const Mat3 axes = R * s.origin.R;
  switch (s.kind) {
    case CollisionShape::Kind::Sphere:
      return centre - s.size.x() * Vec3::UnitZ();
    case CollisionShape::Kind::Box: {
      Vec3 p = centre;
      for (int i = 0; i < 3; ++i) p -= s.size[i] * (axes(2, i) >= 0.0 ? 1.0 : -1.0) * axes.col(i);
      return p;
    }
    case CollisionShape::Kind::Cylinder: {
      const Vec3 w = axes.col(2);
      const Vec3 cap = centre - s.size.y() * (w.z() >= 0.0 ? 1.0 : -1.0) * w;
      Vec3 down = -(Vec3::UnitZ() - w.z() * w);  // steepest descent across the axis
      if (down.norm() < 1e-9) return cap;        // axis vertical: the flat end is lowest
      return cap + s.size.x() * down.normalized();
    }
    case CollisionShape::Kind::Mesh: {
      Vec3 low = centre;
      double z = std::numeric_limits<double>::infinity();
      for (const Vec3& v : s.vertices)
        if (const Vec3 p = centre + axes * v; p.z() < z) {
          z = p.z();
          low = p;
        }
      return low;
    }
  }
  return centre;
}

bool usable(const CollisionShape& s) { return s.kind != CollisionShape::Kind::Mesh || !s.vertices.empty(); }

/// The thinnest half width of a shape: the radius of the sphere that stands for its rim.
double halfWidth(const CollisionShape& s) {
  switch (s.kind) {
    case CollisionShape::Kind::Sphere:
    case CollisionShape::Kind::Cylinder:
      return s.size.x();
    case CollisionShape::Kind::Box:
      return s.size.minCoeff();
    case CollisionShape::Kind::Mesh:
      break;
  }
  Vec3 lo = s.vertices.front(), hi = lo;
  for (const Vec3& v : s.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return 0.5 * (hi - lo).minCoeff();
}

CollisionShape toShape(const urdf::Collision& c) {
  CollisionShape s;
  s.origin = detail::toTransform(c.origin);
  switch (c.geometry->type) {
    case urdf::Geometry::SPHERE:
      s.kind = CollisionShape::Kind::Sphere;
      s.size.x() = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    case urdf::Geometry::BOX: {
      const auto& d = static_cast<const urdf::Box&>(*c.geometry).dim;
      s.kind = CollisionShape::Kind::Box;
      s.size = 0.5 * Vec3(d.x, d.y, d.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = CollisionShape::Kind::Cylinder;
      s.size = Vec3(cyl.radius, 0.5 * cyl.length, 0.0);
      break;
    }
    default: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*c.geometry);
      s.kind = CollisionShape::Kind::Mesh;
      s.mesh = mesh.filename;
      s.size = Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      break;
    }
  }
  return s;
}

/// A mesh's vertices, where its file is found and in a format read.
void readMesh(CollisionShape& s, const std::string& urdf_path,
              const std::vector<std::string>& package_paths) {
  s.mesh_file = resolveMeshPath(s.mesh, urdf_path, package_paths);
  if (s.mesh_file.empty()) {
    s.mesh_problem = "'" + s.mesh + "' not found";
    return;
  }
  try {
    s.vertices = loadMeshVertices(s.mesh_file, s.size);
    if (s.vertices.empty())
      s.mesh_problem = "'" + s.mesh_file + "': a format not read (STL, OBJ, COLLADA are)";
  } catch (const ModelError& e) {
    s.mesh_problem = e.what();
  }
}

const char* kindName(CollisionShape::Kind k) {
  switch (k) {
    case CollisionShape::Kind::Sphere:
      return "sphere";
    case CollisionShape::Kind::Box:
      return "box";
    case CollisionShape::Kind::Cylinder:
      return "cylinder";
    case CollisionShape::Kind::Mesh:
      break;
  }
  return "mesh";
}

}  // namespace

std::map<std::string, std::vector<CollisionShape>> collisionShapes(
    const std::string& urdf_path, const UrdfOptions& options, const std::vector<std::string>& package_paths) {
  const detail::UrdfTree tree =
      detail::parseUrdfTree(detail::readTextFile(urdf_path, "URDF"), urdf_path, options);
  std::map<std::string, std::vector<CollisionShape>> shapes;
  for (const auto& [name, link] : tree.model->links_) {
    auto& list = shapes[name];
    for (const auto& c : link->collision_array)
      if (c && c->geometry) {
        list.push_back(toShape(*c));
        if (list.back().kind == CollisionShape::Kind::Mesh) readMesh(list.back(), urdf_path, package_paths);
      }
  }
  return shapes;
}

double depthBelowOrigin(const CollisionShape& shape, const Mat3& R) { return -lowestPoint(shape, R).z(); }

ContactSphere lowestContactSphere(const std::vector<CollisionShape>& shapes, const Mat3& R,
                                  double guess_radius) {
  const CollisionShape* lowest = nullptr;
  std::string unread;
  bool meshes = false;
  for (const auto& s : shapes) {
    if (!usable(s)) {
      meshes = true;
      if (!s.mesh_problem.empty()) unread += (unread.empty() ? "" : "; ") + s.mesh_problem;
      continue;
    }
    if (!lowest || depthBelowOrigin(s, R) > depthBelowOrigin(*lowest, R)) lowest = &s;
  }
  ContactSphere sphere;
  if (!lowest) {
    sphere.radius = guess_radius;
    sphere.guessed = true;
    sphere.from = meshes ? "a mesh only" + (unread.empty() ? std::string() : " (" + unread + ")") +
                               ": radius guessed, at the link origin"
                         : "no collision shape: radius guessed, at the link origin";
    return sphere;
  }
  sphere.from =
      lowest->kind == CollisionShape::Kind::Mesh ? "mesh " + lowest->mesh_file : kindName(lowest->kind);
  if (lowest->kind == CollisionShape::Kind::Sphere) {
    sphere.radius = lowest->size.x();
    sphere.centre = lowest->origin.p;
    return sphere;
  }
  // A rim, a corner or a vertex: the bottom of a sphere as wide as the shape's thinnest
  // half width.
  sphere.radius = halfWidth(*lowest);
  sphere.centre = R.transpose() * (lowestPoint(*lowest, R) + sphere.radius * Vec3::UnitZ());
  return sphere;
}

std::map<std::string, ContactSphere> footContactSpheres(
    const RobotModel& model, const VecX& q, const std::map<std::string, std::vector<CollisionShape>>& shapes,
    const std::vector<std::string>& feet, double guess_radius) {
  RobotData data(model);
  forwardKinematics(model, data, q);
  std::map<std::string, ContactSphere> spheres;
  static const std::vector<CollisionShape> none;
  for (const auto& foot : feet) {
    const auto it = shapes.find(foot);
    const Mat3 R = framePlacement(model, data, model.frameId(foot)).R;
    spheres[foot] = lowestContactSphere(it == shapes.end() ? none : it->second, R, guess_radius);
  }
  return spheres;
}

}  // namespace dwmpc
