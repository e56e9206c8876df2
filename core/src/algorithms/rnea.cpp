#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>

namespace dwmpc {

namespace detail {

void rneaPass(const RobotModel& model, RobotData& data, const VecX& v, const VecX& a,
              const std::vector<int>& contact_frames, const VecX& lambda) {
  const int nb = static_cast<int>(model.bodies.size());
  Vec6 a0 = Vec6::Zero();
  a0.head<3>() = -model.gravity;  // gravity as an upward acceleration of the world
  data.a_world = a0;
  if (model.base == BaseType::Floating) {
    const auto SR = data.S.middleCols<3>(3);
    const Vec6 rot_rate = SR * v.segment<3>(3);
    data.a_base_translation = a0;
    data.a_base_translation.head<3>() += a.head<3>();
    data.oa[0] = data.a_base_translation + SR * a.segment<3>(3) + motionCross(data.ov[0], rot_rate);
  } else {
    data.a_base_translation = a0;
    data.oa[0] = a0;
  }
  for (int i = 1; i < nb; ++i) {
    const Body& b = model.bodies[i];
    const auto s = data.S.col(b.idx_v);
    data.oa[i] = data.oa[b.parent] + s * a[b.idx_v] + motionCross(data.ov[i], s * v[b.idx_v]);
  }
  for (int i = 0; i < nb; ++i) data.fext[i].setZero();
  data.contact_points.resize(contact_frames.size());
  for (std::size_t c = 0; c < contact_frames.size(); ++c) {
    const Frame& fr = model.frames[contact_frames[c]];
    data.contact_points[c] = data.oMb[fr.body].act(fr.placement.p);
    data.fext[fr.body] += pointForce(lambda.segment<3>(3 * c), data.contact_points[c]);
  }
  for (int i = 0; i < nb; ++i) {
    data.h[i] = data.oI[i] * data.ov[i];
    data.Ia[i] = data.oI[i] * data.oa[i];
    data.f[i] = data.Ia[i] + forceCross(data.ov[i], data.h[i]) - data.fext[i];
    data.F[i] = data.f[i];
  }
  for (int i = nb - 1; i >= 1; --i) data.F[model.bodies[i].parent] += data.F[i];
  for (int k = 0; k < model.nv; ++k) data.tau[k] = data.S.col(k).dot(data.F[model.dof_body[k]]);
}

}  // namespace detail

const VecX& rnea(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v, const VecX& a,
                 const std::vector<int>& contact_frames, const VecX& lambda) {
  forwardKinematics(model, data, q, v);
  detail::rneaPass(model, data, v, a, contact_frames, lambda);
  return data.tau;
}

const VecX& bias(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v) {
  return rnea(model, data, q, v, VecX::Zero(model.nv));
}

}  // namespace dwmpc
