#include <dwmpc/algorithms/kinematics.hpp>

namespace dwmpc {

namespace {

Mat3 jointRotation(const Body& b, double qi) {
  return b.joint_type == JointType::Revolute ? Mat3(Eigen::AngleAxisd(qi, b.axis)) : Mat3::Identity();
}

}  // namespace

void forwardKinematics(const RobotModel& model, RobotData& data, const VecX& q) {
  const int nb = static_cast<int>(model.bodies.size());
  if (model.base == BaseType::Floating) {
    Quat quat(q[3], q[4], q[5], q[6]);
    quat.normalize();
    data.oMb[0].R = quat.toRotationMatrix();
    data.oMb[0].p = q.head<3>();
    for (int k = 0; k < 3; ++k) {
      data.S.col(k) << Vec3::Unit(k), Vec3::Zero();
      const Vec3 axis = data.oMb[0].R.col(k);
      data.S.col(3 + k) << data.oMb[0].p.cross(axis), axis;
    }
  } else {
    data.oMb[0] = Transform();
  }
  for (int i = 1; i < nb; ++i) {
    const Body& b = model.bodies[i];
    const double qi = q[b.idx_q];
    Transform local = b.placement;
    if (b.joint_type == JointType::Revolute) {
      local.R = b.placement.R * jointRotation(b, qi);
    } else {
      local.p = b.placement.p + b.placement.R * (b.axis * qi);
    }
    data.oMb[i] = data.oMb[b.parent] * local;
    const Vec3 axis = data.oMb[i].R * b.axis;
    if (b.joint_type == JointType::Revolute)
      data.S.col(b.idx_v) << data.oMb[i].p.cross(axis), axis;
    else
      data.S.col(b.idx_v) << axis, Vec3::Zero();
  }
  for (int i = 0; i < nb; ++i) {
    const Body& b = model.bodies[i];
    const Mat3& R = data.oMb[i].R;
    data.oI[i] = spatialInertia(b.mass, data.oMb[i].act(b.com), R * b.inertia * R.transpose());
  }
}

void forwardKinematics(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v) {
  forwardKinematics(model, data, q);
  const int nb = static_cast<int>(model.bodies.size());
  if (model.base == BaseType::Floating) {
    data.v_base_translation << v.head<3>(), Vec3::Zero();
    data.ov[0] = data.v_base_translation + data.S.middleCols<3>(3) * v.segment<3>(3);
  } else {
    data.v_base_translation.setZero();
    data.ov[0].setZero();
  }
  for (int i = 1; i < nb; ++i) {
    const Body& b = model.bodies[i];
    data.ov[i] = data.ov[b.parent] + data.S.col(b.idx_v) * v[b.idx_v];
  }
}

Transform framePlacement(const RobotModel& model, const RobotData& data, int frame) {
  const Frame& f = model.frames[frame];
  return data.oMb[f.body] * f.placement;
}

void frameJacobian(const RobotModel& model, const RobotData& data, int frame, Eigen::Ref<MatX> J) {
  J.setZero();
  const Frame& f = model.frames[frame];
  const Vec3 p = data.oMb[f.body].act(f.placement.p);
  for (int k = 0; k < model.nv; ++k) {
    if (!model.isAncestorOrSelf(model.dof_body[k], f.body)) continue;
    const auto s = data.S.col(k);
    J.block<3, 1>(0, k) = s.head<3>() + s.tail<3>().cross(p);
    J.block<3, 1>(3, k) = s.tail<3>();
  }
}

void contactJacobian(const RobotModel& model, const RobotData& data, const std::vector<int>& contact_frames,
                     Eigen::Ref<MatX> Jc) {
  Jc.setZero();
  for (std::size_t c = 0; c < contact_frames.size(); ++c) {
    const Frame& f = model.frames[contact_frames[c]];
    const Vec3 p = data.oMb[f.body].act(f.placement.p);
    for (int b = f.body; b >= 0; b = model.bodies[b].parent) {
      const int k0 = b == 0 ? 0 : model.bodies[b].idx_v;
      const int k1 = b == 0 ? model.nbase_v : k0 + 1;
      for (int k = k0; k < k1; ++k) {
        const auto s = data.S.col(k);
        Jc.block<3, 1>(3 * c, k) = s.head<3>() + s.tail<3>().cross(p);
      }
    }
  }
}

Vec3 frameLinearVelocity(const RobotModel& model, const RobotData& data, int frame) {
  const Frame& f = model.frames[frame];
  return pointVelocity(data.ov[f.body], data.oMb[f.body].act(f.placement.p));
}

void frameLinearVelocityDerivative(const RobotModel& model, const RobotData& data, int frame,
                                   Eigen::Ref<MatX> dv_dq) {
  // Moving coordinate k along s moves the frame's body: its twist changes by
  // s x (v_body - vp), its origin by the velocity of s at that point.
  dv_dq.setZero();
  const Frame& f = model.frames[frame];
  const Vec3 p = data.oMb[f.body].act(f.placement.p);
  const Vec6& vb = data.ov[f.body];
  for (int k = 0; k < model.nv; ++k) {
    const int b = model.dof_body[k];
    if (!model.isAncestorOrSelf(b, f.body)) continue;
    const Vec6 vp =
        b > 0 ? data.ov[model.bodies[b].parent] : (k < 3 ? Vec6::Zero() : data.v_base_translation);
    const Vec6 s = data.S.col(k);
    dv_dq.col(k) = pointVelocity(motionCross(s, vb - vp), p) + vb.tail<3>().cross(pointVelocity(s, p));
  }
}

CenterOfMass centerOfMass(const RobotModel& model, RobotData& data, const VecX& q) {
  forwardKinematics(model, data, q);
  CenterOfMass c;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    c.mass += b.mass;
    c.position += b.mass * data.oMb[i].act(b.com);
  }
  if (c.mass > 0.0) c.position /= c.mass;
  return c;
}

}  // namespace dwmpc
