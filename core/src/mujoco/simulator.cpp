#include <mujoco/mujoco.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/mujoco/simulator.hpp>

#include "simulator_impl.hpp"

namespace dwmpc {

namespace {

// MuJoCo's own handler prints its warnings to stdout (into `dwmpc sim --json`'s object) and
// appends them to MUJOCO_LOG.TXT in the working directory: they go to the project's log
// (stderr) instead, from the moment this library is loaded.
void logMujocoWarning(const char* message) { spdlog::warn("MuJoCo: {}", message); }
const bool kMujocoWarningsLogged = [] {
  mju_user_warning = logMujocoWarning;
  return true;
}();

}  // namespace

Simulator::Simulator(const RobotModel& model, const std::string& mjcf_path,
                     const std::vector<std::string>& feet)
    : impl_(std::make_unique<Impl>()) {
  char error[1000] = "";
  impl_->m = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
  if (!impl_->m) throw ModelError(mjcf_path + ": MuJoCo cannot load it: " + error);
  mjModel* m = impl_->m;
  impl_->d = mj_makeData(m);
  if (model.base != BaseType::Floating || m->nq != model.nq || m->nv != model.nv)
    throw ModelError(mjcf_path + ": expected a floating base with nq = " + std::to_string(model.nq) +
                     ", nv = " + std::to_string(model.nv) + " (as " + model.source + ")");
  impl_->qmap.resize(model.nq);
  impl_->vmap.resize(model.nv);
  for (int k = 0; k < 7; ++k) impl_->qmap[k] = k;
  for (int k = 0; k < 6; ++k) impl_->vmap[k] = k;
  for (int j = 0; j < model.nj; ++j) {
    const Body& b = model.bodies[j + 1];
    const int jid = mj_name2id(m, mjOBJ_JOINT, b.joint_name.c_str());
    const int aid = mj_name2id(m, mjOBJ_ACTUATOR, b.joint_name.c_str());
    if (jid < 0 || aid < 0)
      throw ModelError(mjcf_path + ": no joint and motor named '" + b.joint_name + "' (from " + model.source +
                       ")");
    impl_->qmap[b.idx_q] = m->jnt_qposadr[jid];
    impl_->vmap[b.idx_v] = m->jnt_dofadr[jid];
    impl_->actuator.push_back(aid);
  }
  impl_->trunk = mj_name2id(m, mjOBJ_BODY, model.bodies[0].name.c_str());
  impl_->floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  if (impl_->trunk < 0 || impl_->floor < 0)
    throw ModelError(mjcf_path + ": needs a body '" + model.bodies[0].name + "' and a geom 'floor'");
  for (const auto& f : feet) {
    const int g = mj_name2id(m, mjOBJ_GEOM, f.c_str());
    if (g < 0) throw ModelError(mjcf_path + ": no foot geom '" + f + "'");
    impl_->foot_geom.push_back(g);
  }
}

Simulator::~Simulator() = default;

double Simulator::timestep() const { return impl_->m->opt.timestep; }
double Simulator::time() const { return impl_->d->time; }

void Simulator::setState(const VecX& q, const VecX& v) {
  for (int k = 0; k < q.size(); ++k) impl_->d->qpos[impl_->qmap[k]] = q[k];
  for (int k = 0; k < v.size(); ++k) impl_->d->qvel[impl_->vmap[k]] = v[k];
  mj_forward(impl_->m, impl_->d);
}

void Simulator::state(VecX& q, VecX& v) const {
  q.resize(impl_->qmap.size());
  v.resize(impl_->vmap.size());
  for (int k = 0; k < q.size(); ++k) q[k] = impl_->d->qpos[impl_->qmap[k]];
  for (int k = 0; k < v.size(); ++k) v[k] = impl_->d->qvel[impl_->vmap[k]];
}

void Simulator::setJointTorques(const VecX& tau) {
  for (int j = 0; j < tau.size(); ++j) impl_->d->ctrl[impl_->actuator[j]] = tau[j];
}

VecX Simulator::appliedJointTorques() const {
  VecX tau(static_cast<Eigen::Index>(impl_->actuator.size()));
  for (std::size_t j = 0; j < impl_->actuator.size(); ++j) {
    const int a = impl_->actuator[j];
    tau[static_cast<Eigen::Index>(j)] = impl_->m->actuator_gear[6 * a] * impl_->d->actuator_force[a];
  }
  return tau;
}

void Simulator::torqueRange(VecX& lower, VecX& upper) const {
  const mjModel* m = impl_->m;
  const auto n = static_cast<Eigen::Index>(impl_->actuator.size());
  lower.setConstant(n, -INFINITY);
  upper.setConstant(n, INFINITY);
  for (Eigen::Index j = 0; j < n; ++j) {
    const int a = impl_->actuator[static_cast<std::size_t>(j)];
    if (!m->actuator_ctrllimited[a]) continue;
    const double gear = m->actuator_gear[6 * a], lo = gear * m->actuator_ctrlrange[2 * a],
                 hi = gear * m->actuator_ctrlrange[2 * a + 1];
    lower[j] = std::min(lo, hi);
    upper[j] = std::max(lo, hi);
  }
}

MatX Simulator::massMatrix() const {
  const mjModel* m = impl_->m;
  mjData* d = impl_->d;
  mj_forward(m, d);  // qM of the current state
  std::vector<mjtNum> full(static_cast<std::size_t>(m->nv) * m->nv);
  mj_fullM(m, full.data(), d->qM);
  const auto nv = static_cast<Eigen::Index>(impl_->vmap.size());
  MatX M(nv, nv);
  for (Eigen::Index r = 0; r < nv; ++r)
    for (Eigen::Index c = 0; c < nv; ++c)
      M(r, c) = full[static_cast<std::size_t>(impl_->vmap[r] * m->nv + impl_->vmap[c])];
  return M;
}

void Simulator::setTrunkForce(const Vec3& force) {
  mjtNum* f = impl_->d->xfrc_applied + 6 * impl_->trunk;
  for (int a = 0; a < 3; ++a) f[a] = force[a];
}

void Simulator::step() { mj_step(impl_->m, impl_->d); }

std::string Simulator::divergence() const {
  const mjData* d = impl_->d;
  const std::pair<int, const char*> checks[] = {
      {mjWARN_BADQPOS, "the simulation diverged: its positions were not finite (MuJoCo reset its state)"},
      {mjWARN_BADQVEL, "the simulation diverged: its velocities were not finite (MuJoCo reset its state)"},
      {mjWARN_BADQACC, "the simulation diverged: its accelerations were not finite (MuJoCo reset its state)"},
      {mjWARN_BADCTRL, "the joint torques were not finite (MuJoCo zeroed them)"}};
  for (const auto& [warning, what] : checks)
    if (d->warning[warning].number > 0) return what;
  return "";
}

std::vector<bool> Simulator::footContacts() const {
  std::vector<bool> touching(impl_->foot_geom.size(), false);
  for (int i = 0; i < impl_->d->ncon; ++i) {
    const mjContact& c = impl_->d->contact[i];
    for (std::size_t f = 0; f < impl_->foot_geom.size(); ++f)
      if ((c.geom1 == impl_->foot_geom[f] && c.geom2 == impl_->floor) ||
          (c.geom2 == impl_->foot_geom[f] && c.geom1 == impl_->floor))
        touching[f] = true;
  }
  return touching;
}

std::vector<double> Simulator::footClearance() const {
  const mjModel* m = impl_->m;
  const mjData* d = impl_->d;
  const double floor = d->geom_xpos[3 * impl_->floor + 2];
  std::vector<double> clearance;
  for (int g : impl_->foot_geom) {
    const double z = d->geom_xpos[3 * g + 2] - floor;
    const double* size = m->geom_size + 3 * g;
    const double* R = d->geom_xmat + 9 * g;  // row-major: R[6..8] is the world z row
    if (m->geom_type[g] == mjGEOM_SPHERE)
      clearance.push_back(z - size[0]);
    else if (m->geom_type[g] == mjGEOM_BOX)  // a flat sole: its lowest corner
      clearance.push_back(z - std::abs(R[6]) * size[0] - std::abs(R[7]) * size[1] - std::abs(R[8]) * size[2]);
    else
      clearance.push_back(NAN);
  }
  return clearance;
}

}  // namespace dwmpc
