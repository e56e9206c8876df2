#include <cmath>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/robot_model.hpp>
#include <dwmpc/util/strings.hpp>

namespace dwmpc {

void RobotModel::finalize() {
  if (bodies.empty()) throw ModelError(source + ": model has no bodies");
  nbase_q = base == BaseType::Floating ? 7 : 0;
  nbase_v = base == BaseType::Floating ? 6 : 0;
  nj = static_cast<int>(bodies.size()) - 1;
  nq = nbase_q + nj;
  nv = nbase_v + nj;
  dof_body.assign(nv, 0);
  dof_group_start.assign(nv, 0);
  for (int k = 0; k < nbase_v; ++k) dof_group_start[k] = k < 3 ? 0 : 3;
  for (int i = static_cast<int>(bodies.size()) - 1; i >= 0; --i) bodies[i].subtree_end = i + 1;
  for (int i = static_cast<int>(bodies.size()) - 1; i >= 1; --i) {
    Body& b = bodies[i];
    if (b.parent < 0 || b.parent >= i)
      throw ModelError(source + ": body '" + b.name + "' must come after its parent");
    bodies[b.parent].subtree_end = std::max(bodies[b.parent].subtree_end, b.subtree_end);
  }
  for (int i = 1; i < static_cast<int>(bodies.size()); ++i) {
    bodies[i].idx_q = nbase_q + i - 1;
    bodies[i].idx_v = nbase_v + i - 1;
    dof_body[bodies[i].idx_v] = i;
    dof_group_start[bodies[i].idx_v] = bodies[i].idx_v;
  }
}

bool RobotModel::hasFrame(const std::string& frame_name) const {
  for (const auto& f : frames)
    if (f.name == frame_name) return true;
  return false;
}

int RobotModel::frameId(const std::string& frame_name) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == frame_name) return static_cast<int>(i);
  throw ModelError(source + ": no frame named '" + frame_name +
                   "' (closest: " + closestNames(frame_name, frameNames()) + ")");
}

int RobotModel::jointIndex(const std::string& joint_name) const {
  for (std::size_t i = 1; i < bodies.size(); ++i)
    if (bodies[i].joint_name == joint_name) return static_cast<int>(i) - 1;
  throw ModelError(source + ": no moving joint named '" + joint_name +
                   "' (closest: " + closestNames(joint_name, jointNames()) + ")");
}

std::vector<std::string> RobotModel::jointNames() const {
  std::vector<std::string> out;
  for (std::size_t i = 1; i < bodies.size(); ++i) out.push_back(bodies[i].joint_name);
  return out;
}

std::vector<int> RobotModel::jointsWithPrefix(const std::vector<std::string>& prefixes) const {
  std::vector<int> out;
  for (int j = 0; j < nj; ++j)
    for (const auto& p : prefixes)
      if (bodies[j + 1].joint_name.rfind(p, 0) == 0) {
        out.push_back(j);
        break;
      }
  return out;
}

std::vector<std::string> RobotModel::frameNames() const {
  std::vector<std::string> out;
  for (const auto& f : frames) out.push_back(f.name);
  return out;
}

double RobotModel::totalMass() const {
  double m = 0.0;
  for (const auto& b : bodies) m += b.mass;
  return m;
}

VecX RobotModel::lowerLimits() const {
  VecX l(nj);
  for (int i = 0; i < nj; ++i) l[i] = bodies[i + 1].lower;
  return l;
}

VecX RobotModel::upperLimits() const {
  VecX u(nj);
  for (int i = 0; i < nj; ++i) u[i] = bodies[i + 1].upper;
  return u;
}

VecX RobotModel::effortLimits() const {
  VecX e(nj);
  for (int i = 0; i < nj; ++i) e[i] = bodies[i + 1].effort;
  return e;
}

VecX RobotModel::velocityLimits() const {
  VecX v(nj);
  for (int i = 0; i < nj; ++i) v[i] = bodies[i + 1].velocity;
  return v;
}

VecX RobotModel::neutral() const {
  VecX q = VecX::Zero(nq);
  if (base == BaseType::Floating) q[3] = 1.0;
  return q;
}

VecX RobotModel::integrate(const VecX& q, const VecX& v) const {
  VecX out(nq);
  integrate(q, v, out);
  return out;
}

void RobotModel::integrate(const VecX& q, const VecX& v, VecX& out) const {
  out = q;
  if (base == BaseType::Floating) {
    out.head<3>() += v.head<3>();
    const Quat q0(q[3], q[4], q[5], q[6]);
    Quat q1 = q0 * Quat(expSO3(v.segment<3>(3)));
    q1.normalize();
    out[3] = q1.w();
    out[4] = q1.x();
    out[5] = q1.y();
    out[6] = q1.z();
  }
  out.tail(nj) += v.tail(nj);
}

VecX RobotModel::difference(const VecX& q0, const VecX& q1) const {
  VecX d(nv);
  difference(q0, q1, d);
  return d;
}

void RobotModel::difference(const VecX& q0, const VecX& q1, VecX& d) const {
  d.resize(nv);
  if (base == BaseType::Floating) {
    d.head<3>() = q1.head<3>() - q0.head<3>();
    const Quat a(q0[3], q0[4], q0[5], q0[6]);
    const Quat b(q1[3], q1[4], q1[5], q1[6]);
    d.segment<3>(3) =
        logSO3((a.normalized().toRotationMatrix().transpose() * b.normalized().toRotationMatrix()));
  }
  d.tail(nj) = q1.tail(nj) - q0.tail(nj);
}

VecX RobotModel::randomConfiguration(std::mt19937& rng) const {
  VecX q = neutral();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  if (base == BaseType::Floating) {
    for (int i = 0; i < 3; ++i) q[i] = u(rng);
    Eigen::Vector4d w(n(rng), n(rng), n(rng), n(rng));
    w.normalize();
    q.segment<4>(3) = w;
  }
  for (int i = 0; i < nj; ++i) {
    const Body& b = bodies[i + 1];
    const double lo = b.lower > -1e10 ? b.lower : -M_PI;
    const double hi = b.upper < 1e10 ? b.upper : M_PI;
    q[b.idx_q] = lo + (hi - lo) * 0.5 * (u(rng) + 1.0);
  }
  return q;
}

}  // namespace dwmpc
