#pragma once
// The vertices of a collision mesh (STL binary or ASCII, Wavefront OBJ, COLLADA), for the
// contact sphere of a foot that has only a mesh. Nothing else of the mesh is read.

#include <dwmpc/model/spatial.hpp>
#include <string>
#include <vector>

namespace dwmpc {

/// The file a URDF's mesh filename names: package://PKG/REST looked up as a folder PKG
/// among the URDF's folder and its ancestors and as PKG/REST or REST under each of
/// package_paths; file:// and relative names against the URDF's folder. Empty when no
/// such file exists.
std::string resolveMeshPath(const std::string& filename, const std::string& urdf_path,
                            const std::vector<std::string>& package_paths);

/// Vertices scaled by scale; empty for a format it does not read. Throws ModelError
/// naming the file for one it cannot parse (or larger than 256 MiB).
std::vector<Vec3> loadMeshVertices(const std::string& path, const Vec3& scale = Vec3::Ones());

}  // namespace dwmpc
