#include <tinyxml.h>

#include <algorithm>
#include <cstring>
#include <dwmpc/model/mesh_vertices.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/util/input_file.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "xml_guard.hpp"

namespace dwmpc {

namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxMeshBytes = 256u << 20;

std::string lowerExtension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::string readBytes(const std::string& path) {
  if (const std::string problem = inputFileProblem(path, "mesh", kMaxMeshBytes); !problem.empty())
    throw ModelError(problem);
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<Vec3> stlVertices(const std::string& path, const std::string& bytes) {
  std::vector<Vec3> v;
  // Binary: an 80-byte header, a triangle count, 50 bytes per triangle (normal, 3 vertices,
  // attribute), which must add up to the file's size; otherwise ASCII ("vertex x y z").
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84 + 50ull * n == bytes.size()) {
      v.reserve(3ull * n);
      for (std::uint32_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) {
          float x[3];
          std::memcpy(x, bytes.data() + 84 + 50ull * t + 12 + 12 * k, 12);
          v.emplace_back(x[0], x[1], x[2]);
        }
      return v;
    }
  }
  std::istringstream in(bytes);
  for (std::string word; in >> word;)
    if (word == "vertex") {
      Vec3 p;
      if (!(in >> p.x() >> p.y() >> p.z())) throw ModelError(path + ": an STL vertex without three numbers");
      v.push_back(p);
    }
  if (v.empty()) throw ModelError(path + ": neither a binary STL nor an ASCII one with vertices");
  return v;
}

std::vector<Vec3> objVertices(const std::string& path, const std::string& bytes) {
  std::vector<Vec3> v;
  std::istringstream in(bytes);
  for (std::string line; std::getline(in, line);) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream l(line.substr(2));
    Vec3 p;
    if (!(l >> p.x() >> p.y() >> p.z()))
      throw ModelError(path + ": an OBJ vertex line without three numbers: " + line);
    v.push_back(p);
  }
  return v;
}

/// COLLADA: every <float_array> a <source> whose id names positions holds (no node
/// transforms: the export frame is taken as the mesh frame).
std::vector<Vec3> daeVertices(const std::string& path, const std::string& bytes) {
  detail::checkXmlInput(bytes, path);
  TiXmlDocument doc;
  doc.Parse(bytes.c_str());
  if (doc.Error()) throw ModelError(path + ": not XML (line " + std::to_string(doc.ErrorRow()) + ")");
  std::vector<Vec3> v;
  std::vector<const TiXmlElement*> stack = {doc.RootElement()};
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    if (!e) continue;
    const char* id = e->Attribute("id");
    if (std::string(e->Value()) == "source" && id && std::string(id).find("position") != std::string::npos)
      if (const TiXmlElement* a = e->FirstChildElement("float_array"); a && a->GetText()) {
        std::istringstream in(a->GetText());
        for (Vec3 p; in >> p.x() >> p.y() >> p.z();) v.push_back(p);
      }
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
  }
  return v;
}

}  // namespace

std::string resolveMeshPath(const std::string& filename, const std::string& urdf_path,
                            const std::vector<std::string>& package_paths) {
  const fs::path urdf_dir = fs::absolute(urdf_path).parent_path();
  auto found = [](const fs::path& p) { return fs::is_regular_file(p) ? p.lexically_normal().string() : ""; };
  constexpr const char* kPackage = "package://";
  if (filename.rfind(kPackage, 0) == 0) {
    const std::string rest = filename.substr(std::strlen(kPackage));
    const std::string pkg = rest.substr(0, rest.find('/'));
    const std::string inside = rest.find('/') == std::string::npos ? "" : rest.substr(rest.find('/') + 1);
    for (fs::path d = urdf_dir; !d.empty(); d = d.parent_path()) {
      if (d.filename() == pkg)
        if (auto p = found(d / inside); !p.empty()) return p;
      if (d == d.root_path()) break;
    }
    for (const auto& base : package_paths) {
      if (auto p = found(fs::path(base) / rest); !p.empty()) return p;
      if (auto p = found(fs::path(base) / inside); !p.empty()) return p;
    }
    return "";
  }
  std::string name = filename;
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  const fs::path p(name);
  return found(p.is_absolute() ? p : urdf_dir / p);
}

std::vector<Vec3> loadMeshVertices(const std::string& path, const Vec3& scale) {
  const std::string ext = lowerExtension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".dae") return {};
  const std::string bytes = readBytes(path);
  std::vector<Vec3> v = ext == ".stl"   ? stlVertices(path, bytes)
                        : ext == ".obj" ? objVertices(path, bytes)
                                        : daeVertices(path, bytes);
  for (Vec3& p : v) {
    if (!p.allFinite()) throw ModelError(path + ": a vertex that is not finite");
    p = p.cwiseProduct(scale);
  }
  return v;
}

}  // namespace dwmpc
