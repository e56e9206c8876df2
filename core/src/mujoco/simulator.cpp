#include <mujoco/mujoco.h>

#include <dwmpc/model/model_error.hpp>
#include <dwmpc/mujoco/simulator.hpp>

#include "simulator_impl.hpp"

namespace dwmpc {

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

void Simulator::setTrunkForce(const Vec3& force) {
  mjtNum* f = impl_->d->xfrc_applied + 6 * impl_->trunk;
  for (int a = 0; a < 3; ++a) f[a] = force[a];
}

void Simulator::step() { mj_step(impl_->m, impl_->d); }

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

}  // namespace dwmpc
