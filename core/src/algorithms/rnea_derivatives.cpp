// Derivation (world frame, see spatial.hpp for conventions). Moving coordinate k by
// eps along its world twist s moves the subtree of k rigidly. With vp, ap the twist and
// acceleration of the frame the joint group of k hangs from, for each body i of the
// subtree (w = v_i - vp, alpha = a_i - ap):
//   d S_j   = s x S_j                    (j in the group of k or below)
//   d I_i   = s x* I_i - I_i s x
//   d v_i   = s x w
//   d a_i   = s x alpha - (s x vp) x w
//   d fext  = (0, (velocity of the contact point under s) x lambda)
// Differentiating v_i with respect to the rate of coordinate k instead:
//   d v_i = s,  d a_i = s x w + vj x s   (vj: twist right after joint group k)
// Bodies outside the subtree do not move; subtree wrenches of the ancestors change by
// the change of the whole subtree's wrench.

#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>
#include <dwmpc/algorithms/rnea_derivatives.hpp>

namespace dwmpc {

namespace {

struct ParentMotion {
  Vec6 vp, ap, vj;
};

ParentMotion parentMotion(const RobotModel& model, const RobotData& data, int k) {
  const int b = model.dof_body[k];
  if (b > 0) {
    const int p = model.bodies[b].parent;
    return {data.ov[p], data.oa[p], data.ov[b]};
  }
  if (k < 3) return {Vec6::Zero(), data.a_world, data.v_base_translation};
  return {data.v_base_translation, data.a_base_translation, data.ov[0]};
}

/// Writes column k of dtau from the subtree wrench changes in data.dF. Rows outside the
/// subtree of k and its ancestors are zero. With a change of the motion subspace
/// (position derivatives), (s x S_j).F = -S_j.(s x* F) is folded into the wrench.
template <typename Column>
void writeRows(const RobotModel& model, RobotData& data, int k, bool with_subspace_change, Column&& out) {
  const int b = model.dof_body[k];
  const auto s = data.S.col(k);
  out.setZero();
  const int end = model.bodies[b].subtree_end;
  for (int i = std::max(b, 1); i < end; ++i) {
    const int j = model.bodies[i].idx_v;
    Vec6 w = data.dF[i];
    if (with_subspace_change) w -= forceCross(s, data.F[i]);
    out[j] = data.S.col(j).dot(w);
  }
  for (int a = b > 0 ? model.bodies[b].parent : -1; a >= 1; a = model.bodies[a].parent)
    out[model.bodies[a].idx_v] = data.S.col(model.bodies[a].idx_v).dot(data.dF[b]);
  if (model.nbase_v == 0) return;
  // Base rows: the base's own subspace moves only under base rotations, and only its
  // rotation columns move (translation columns are fixed in the world).
  Vec6 w0 = data.dF[b];
  for (int j = 0; j < 6; ++j) {
    if (b == 0 && with_subspace_change && j == 3) w0 -= forceCross(s, data.F[0]);
    out[j] = data.S.col(j).dot(w0);
  }
}

void accumulateSubtree(const RobotModel& model, RobotData& data, int b) {
  for (int i = model.bodies[b].subtree_end - 1; i > b; --i) data.dF[model.bodies[i].parent] += data.dF[i];
}

}  // namespace

namespace detail {

void rneaDerivativeColumn(const RobotModel& model, RobotData& data, int k,
                          const std::vector<int>& contact_frames, const VecX& lambda, bool with_position) {
  const Vec6 s = data.S.col(k);
  const int b = model.dof_body[k];
  const int end = model.bodies[b].subtree_end;
  const ParentMotion pm = parentMotion(model, data, k);
  const Vec6 s_vp = motionCross(s, pm.vp);
  const Vec6 s_ap = motionCross(s, pm.ap);

  // d/dq_k. Translating the whole robot changes no generalised force (the physics is
  // translation invariant: s x* F and (s x S_j).F cancel), so those columns are zero.
  // Both invariances are checked against finite differences in test_derivatives.
  if (!with_position) {
    // the caller writes the position column
  } else if (k < 3 && model.base == BaseType::Floating) {
    data.dtau_dq.col(k).setZero();
  } else {
    for (int i = b; i < end; ++i) {
      const Mat6& I = data.oI[i];
      const Vec6 w = data.ov[i] - pm.vp;
      const Vec6 dv = motionCross(s, w);
      Vec6 df = forceCross(s, data.Ia[i]) - I * (s_ap + motionCross(s_vp, w)) + forceCross(dv, data.h[i]) +
                forceCross(data.ov[i], forceCross(s, data.h[i]) - I * s_vp);
      for (std::size_t c = 0; c < contact_frames.size(); ++c) {
        if (model.frames[contact_frames[c]].body != i) continue;
        const Vec3 dp = pointVelocity(s, data.contact_points[c]);
        df.tail<3>() -= dp.cross(lambda.segment<3>(3 * c));
      }
      data.dF[i] = df;
    }
    accumulateSubtree(model, data, b);
    writeRows(model, data, k, true, data.dtau_dq.col(k));
  }

  // d/dv_k. A uniform change of the base's world linear velocity is a Galilean boost of
  // the whole robot: it changes no force, so those columns are zero as well.
  if (k < 3 && model.base == BaseType::Floating) {
    data.dtau_dv.col(k).setZero();
    return;
  }
  for (int i = b; i < end; ++i) {
    const Mat6& I = data.oI[i];
    const Vec6 da = motionCross(s, data.ov[i] - pm.vp) + motionCross(pm.vj, s);
    data.dF[i] = I * da + forceCross(s, data.h[i]) + forceCross(data.ov[i], I * s);
  }
  accumulateSubtree(model, data, b);
  writeRows(model, data, k, false, data.dtau_dv.col(k));
}

void baseRotationPositionColumn(RobotData& data, int k, const VecX& a, const MatX& Jc, const VecX& lambda) {
  const Vec3 n = data.S.col(k).tail<3>();
  // a_world is -g: a_lin - g = a_lin + a_world (linear part).
  const Vec3 turned_acceleration = n.cross(a.head<3>() + data.a_world.head<3>());
  auto out = data.dtau_dq.col(k);
  out.noalias() = -data.M.leftCols<3>() * turned_acceleration;
  for (int c = 0; c < lambda.size() / 3; ++c)
    out.noalias() += Jc.middleRows<3>(3 * c).transpose() * n.cross(lambda.segment<3>(3 * c));
  out.head<3>() += n.cross(data.tau.head<3>());
}

}  // namespace detail

void rneaDerivatives(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v, const VecX& a,
                     const std::vector<int>& contact_frames, const VecX& lambda,
                     const std::vector<int>& columns) {
  forwardKinematics(model, data, q, v);
  detail::rneaPass(model, data, v, a, contact_frames, lambda);
  if (columns.empty()) {
    for (int k = 0; k < model.nv; ++k) detail::rneaDerivativeColumn(model, data, k, contact_frames, lambda);
  } else {
    for (int k : columns) detail::rneaDerivativeColumn(model, data, k, contact_frames, lambda);
  }
}

}  // namespace dwmpc
