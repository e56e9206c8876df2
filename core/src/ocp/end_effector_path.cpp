#include <cmath>
#include <dwmpc/ocp/end_effector_path.hpp>

namespace dwmpc {

namespace {
/// A corner of the triangle on its circumcircle, in the plane (e1, e2) across the axis.
Vec3 corner(int i, double size, const Vec3& e1, const Vec3& e2) {
  const double radius = size / std::sqrt(3.0), angle = M_PI / 2 + 2 * M_PI * i / 3;
  return radius * (std::cos(angle) * e1 + std::sin(angle) * e2);
}
}  // namespace

Vec3 TriangularSpiral::at(double t) const {
  const Vec3 a = axis.normalized();
  Vec3 e1 = Vec3::UnitZ().cross(a);
  if (e1.norm() < 1e-9) e1 = Vec3::UnitX();  // vertical axis: any horizontal direction
  e1.normalize();
  const Vec3 e2 = a.cross(e1);
  const double loops = t / period, s = 3.0 * (loops - std::floor(loops));
  const int side = std::min(2, static_cast<int>(s));
  const double f = s - side;
  const Vec3 on_triangle = (1 - f) * corner(side, size, e1, e2) + f * corner((side + 1) % 3, size, e1, e2);
  return pitch * loops * a + on_triangle - corner(0, size, e1, e2);
}

void setEndEffectorReferences(const TriangularSpiral& path, const Vec3& origin, double t0,
                              const std::vector<double>& dt, std::vector<NodeReference>& refs) {
  double t = t0;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    refs[k].track_end_effector = true;
    refs[k].end_effector_position = origin + path.at(t);
    if (k < dt.size()) t += dt[k];
  }
}

}  // namespace dwmpc
