#include <algorithm>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace dwmpc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<int> range(int n) {
  std::vector<int> r(n);
  std::iota(r.begin(), r.end(), 0);
  return r;
}

Vec3 weights3(const Vec3& w, double scale = 1.0) { return scale * w; }

// A plain matrix, not the Identity() expression: a Ref<const MatX> binds to it in place,
// while an expression would be evaluated into a heap temporary at every call.
const Mat3 kIdentity3 = Mat3::Identity();

/// Writes constraint rows lower <= c <= upper straight into a node's evaluation; the
/// number of rows is known in advance, so nothing is allocated once sizes settle.
class ConstraintRows {
 public:
  ConstraintRows(NodeEvaluation& e, int rows, int nz) : e_(e) {
    e.c.resize(rows);
    e.lower.resize(rows);
    e.upper.resize(rows);
    if (e.c_z.rows() != rows || e.c_z.cols() != nz) e.c_z.resize(rows, nz);
    e.c_z.setZero();
  }
  /// Adds a row and returns its Jacobian row to fill.
  Eigen::Block<MatX, 1, Eigen::Dynamic, false> add(double value, double lower, double upper) {
    e_.c[next_] = value;
    e_.lower[next_] = lower;
    e_.upper[next_] = upper;
    return e_.c_z.row(next_++);
  }
  int count() const { return next_; }

 private:
  NodeEvaluation& e_;
  int next_ = 0;
};

}  // namespace

double OcpEvaluation::violation() const {
  double v = initial_defect.size() ? initial_defect.cwiseAbs().maxCoeff() : 0.0;
  for (const auto& n : nodes) {
    if (n.defect.size()) v = std::max(v, n.defect.cwiseAbs().maxCoeff());
    for (int i = 0; i < n.c.size(); ++i) v = std::max({v, n.lower[i] - n.c[i], n.c[i] - n.upper[i]});
  }
  return v;
}

bool OcpEvaluation::ok() const {
  for (const auto& n : nodes)
    if (!n.dynamics_ok || !std::isfinite(n.cost)) return false;
  return true;
}

OcpProblem::OcpProblem(const RobotModel& model, std::vector<int> contact_frames, std::vector<int> own_joints,
                       std::vector<int> own_contacts, std::vector<double> dt, OcpWeights weights,
                       OcpLimits limits, bool own_base, std::vector<int> shared_contacts)
    : model_(model),
      contact_frames_(std::move(contact_frames)),
      own_joints_(std::move(own_joints)),
      own_contacts_(std::move(own_contacts)),
      shared_contacts_(std::move(shared_contacts)),
      dt_(std::move(dt)),
      weights_(weights),
      limits_(limits) {
  if (dt_.empty()) throw std::invalid_argument("OcpProblem: the horizon needs at least one interval");
  for (double h : dt_)
    if (!(h > 0.0)) throw std::invalid_argument("OcpProblem: every dt must be positive");
  if (weights_.joint_position_per_joint.size() && weights_.joint_position_per_joint.size() != model.nj)
    throw std::invalid_argument("OcpProblem: joint_position_per_joint needs one weight per joint");
  nbase_ = own_base ? model.nbase_v : 0;
  for (int c : shared_contacts_)
    if (std::find(own_contacts_.begin(), own_contacts_.end(), c) != own_contacts_.end())
      throw std::invalid_argument("OcpProblem: a contact is both own and shared");
  if (!shared_contacts_.empty() && nbase_ == 0)
    throw std::invalid_argument("OcpProblem: shared contact forces act on the base; this subsystem has none");
  force_contacts_ = own_contacts_;
  force_contacts_.insert(force_contacts_.end(), shared_contacts_.begin(), shared_contacts_.end());
  for (int k = 0; k < nbase_; ++k) dofs_.push_back(k);
  own_joint_slot_.assign(model.nj, -1);
  for (std::size_t t = 0; t < own_joints_.size(); ++t) {
    own_joint_slot_.at(own_joints_[t]) = static_cast<int>(t);
    dofs_.push_back(model.nbase_v + own_joints_[t]);
  }
  ndof_ = static_cast<int>(dofs_.size());
  data_ = std::make_unique<RobotData>(model);
  step_ = std::make_unique<EulerStep>(model, contact_frames_, own_joints_, force_contacts_, own_base);
  J_ = MatX::Zero(6, model.nv);
  Jq_ = MatX::Zero(3, ndof_);
  dvdq_ = MatX::Zero(3, model.nv);
  q0_ = model.neutral();
  v0_ = VecX::Zero(model.nv);
}

OcpProblem OcpProblem::wholeBody(const RobotModel& model, std::vector<int> contact_frames,
                                 std::vector<double> dt, OcpWeights weights, OcpLimits limits) {
  const int nc = static_cast<int>(contact_frames.size());
  return OcpProblem(model, std::move(contact_frames), range(model.nj), range(nc), std::move(dt), weights,
                    limits, true);
}

void OcpProblem::setEndEffector(int frame) {
  if (frame < -1 || frame >= static_cast<int>(model_.frames.size()))
    throw std::invalid_argument("OcpProblem::setEndEffector: no frame " + std::to_string(frame));
  end_effector_ = frame;
  carries_end_effector_ = false;
  if (frame < 0) return;
  // Carried by the owner of the joint that moves the frame's body.
  const int body = model_.frames[frame].body;
  carries_end_effector_ = body == 0 ? nbase_ > 0 : own_joint_slot_[body - 1] >= 0;
}

void OcpProblem::setReferences(const std::vector<NodeReference>& references) {
  if (static_cast<int>(references.size()) != horizon() + 1)
    throw std::invalid_argument("OcpProblem: expected " + std::to_string(horizon() + 1) +
                                " node references, got " + std::to_string(references.size()));
  for (const auto& r : references) {
    if (r.joint_positions.size() != model_.nj || r.stance.size() != contact_frames_.size() ||
        r.foot_positions.size() != contact_frames_.size())
      throw std::invalid_argument("OcpProblem: a node reference has the wrong number of joints or contacts");
  }
  references_ = references;  // into the last ones' storage: no allocation once the sizes settle
}

void OcpProblem::setInitialState(const VecX& q0, const VecX& v0) {
  if (q0.size() != model_.nq || v0.size() != model_.nv)
    throw std::invalid_argument("OcpProblem: initial state has the wrong size");
  q0_ = q0;
  v0_ = v0;
}

void OcpProblem::addResidual(NodeEvaluation& e, const Vec3& r, const Eigen::Ref<const MatX>& J, const Vec3& W,
                             int offset) {
  const int m = static_cast<int>(r.size()), w = static_cast<int>(J.cols());
  for (int i = 0; i < m; ++i) {
    if (W[i] == 0.0) continue;
    e.cost += 0.5 * W[i] * r[i] * r[i];
    e.gradient.segment(offset, w) += W[i] * r[i] * J.row(i).transpose();
    e.hessian.block(offset, offset, w, w).noalias() += W[i] * J.row(i).transpose() * J.row(i);
  }
}

namespace {
/// cost += 1/2 W r^2 for a residual r = z_i + const (a selection of one variable).
void addScalarResidual(NodeEvaluation& e, double r, double W, int i) {
  if (W == 0.0) return;
  e.cost += 0.5 * W * r * r;
  e.gradient[i] += W * r;
  e.hessian(i, i) += W;
}
}  // namespace

void OcpProblem::addStateCosts(int k, const OcpTrajectory& w, NodeEvaluation& e, double scale) {
  const NodeReference& ref = references_[k];
  const VecX& q = w.q[k];
  const VecX& v = w.v[k];
  const int n = ndof_;
  const OcpWeights& W = weights_;
  if (nbase_ > 0) {
    // Subsystems that share the base share its cost (ConsensusTerms::base_share).
    const double bs = scale * consensus_.base_share;
    const Mat3 R = Quat(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
    addResidual(e, q.head<3>() - ref.base_position, kIdentity3, weights3(W.base_position, bs), 0);
    const Vec3 r_ori = logSO3(ref.base_orientation.normalized().toRotationMatrix().transpose() * R);
    addResidual(e, r_ori, rightJacobianInverseSO3(r_ori), weights3(W.base_orientation, bs), 3);
    addResidual(e, v.head<3>() - ref.base_linear_velocity, kIdentity3, weights3(W.base_linear_velocity, bs),
                n);
    addResidual(e, v.segment<3>(3) - ref.base_angular_velocity, kIdentity3,
                weights3(W.base_angular_velocity, bs), n + 3);
  }
  for (std::size_t t = 0; t < own_joints_.size(); ++t) {
    const Body& b = model_.bodies[own_joints_[t] + 1];
    const int zi = nbase_ + static_cast<int>(t);
    const double wq =
        W.joint_position_per_joint.size() ? W.joint_position_per_joint[own_joints_[t]] : W.joint_position;
    addScalarResidual(e, q[b.idx_q] - ref.joint_positions[own_joints_[t]], scale * wq, zi);
    addScalarResidual(e, v[b.idx_v], scale * W.joint_velocity, n + zi);
  }
  if (carries_end_effector_ && ref.track_end_effector)
    addFramePositionCost(end_effector_, ref.end_effector_position, weights3(W.end_effector_position, scale),
                         e);
  // Swing feet along their trajectories.
  for (int c : own_contacts_)
    if (!ref.stance[c] && !(c < static_cast<int>(ref.lifted.size()) && ref.lifted[c]))
      addFramePositionCost(contact_frames_[c], ref.foot_positions[c], weights3(W.foot_position, scale), e);
}

void OcpProblem::addFramePositionCost(int frame, const Vec3& target, const Vec3& W, NodeEvaluation& e) {
  // The frame's world position against the target, its Jacobian over the own coordinates.
  RobotData& d = *data_;
  frameJacobian(model_, d, frame, J_);
  for (int i = 0; i < ndof_; ++i) Jq_.col(i) = J_.block<3, 1>(0, dofs_[i]);
  addResidual(e, framePlacement(model_, d, frame).p - target, Jq_, W, 0);
}

template <class Scalar, class Rotation>
void OcpProblem::forEachStateOffset(int k, const OcpTrajectory& w, const VecX& q_anchor, const VecX& v_anchor,
                                    Scalar&& scalar, Rotation&& rotation) {
  const int n = ndof_;
  model_.difference(q_anchor, w.q[k], dq_prox_);
  for (int i = 0; i < n; ++i) {
    const int d = dofs_[i];
    scalar(n + i, w.v[k][d] - v_anchor[d]);
    if (nbase_ > 0 && i >= 3 && i < 6) continue;  // rotation below
    scalar(i, dq_prox_[d]);
  }
  if (nbase_ > 0) rotation(Vec3(dq_prox_.segment<3>(3)));
}

template <class F>
void OcpProblem::forEachTargetTerm(int k, const OcpTrajectory& w, bool twist, bool forces, F&& f) const {
  const ConsensusTerms& ct = consensus_;
  if (!ct.active) return;
  const int n = ndof_;
  if (twist && nbase_ == 6 && k > 0) {  // node 0 is the measurement
    const Vec6& target = ct.base_twist_target.at(k);
    for (int i = 0; i < 6; ++i) f(n + i, w.v[k][i] - target[i], ct.rho[i]);
  }
  if (forces && k < horizon() && ct.rho_force > 0.0 && !ct.force_target.empty()) {
    const int zl = 2 * n + static_cast<int>(own_joints_.size());
    for (std::size_t cc = 0; cc < force_contacts_.size(); ++cc) {
      const int c = force_contacts_[cc];
      for (int a = 0; a < 3; ++a)
        f(zl + 3 * static_cast<int>(cc) + a, w.lambda[k][3 * c + a] - ct.force_target.at(k)[3 * c + a],
          ct.rho_force);
    }
  }
}

void OcpProblem::addConsensusCosts(int k, const OcpTrajectory& w, NodeEvaluation& e) {
  const ConsensusTerms& ct = consensus_;
  if (!ct.active || k == 0) return;
  forEachTargetTerm(k, w, true, false, [&](int z, double r, double W) { addScalarResidual(e, r, W, z); });
  if (ct.sigma > 0.0 && !ct.proximal_q.empty()) {
    forEachStateOffset(
        k, w, ct.proximal_q.at(k), ct.proximal_v.at(k),
        [&](int z, double offset) { addScalarResidual(e, offset, ct.sigma, z); },
        [&](const Vec3& r) { addResidual(e, r, rightJacobianInverseSO3(r), Vec3::Constant(ct.sigma), 3); });
  }
}

void OcpProblem::addSensitivityCost(int k, const OcpTrajectory& w, NodeEvaluation& e) {
  const ConsensusTerms& ct = consensus_;
  if (!ct.active || k == 0 || ct.sensitivity_gradient.empty()) return;
  const VecX& g = ct.sensitivity_gradient.at(k);
  forEachStateOffset(
      k, w, ct.sensitivity_q.at(k), ct.sensitivity_v.at(k),
      [&](int z, double offset) {
        e.cost += g[z] * offset;
        e.gradient[z] += g[z];
      },
      [&](const Vec3& r) {
        e.cost += g.segment<3>(3).dot(r);
        e.gradient.segment<3>(3) += rightJacobianInverseSO3(r).transpose() * g.segment<3>(3);
      });
  if (k == horizon() || g.size() == nx() || ct.sensitivity_lambda.empty()) return;
  const int zl = 2 * ndof_ + static_cast<int>(own_joints_.size());
  for (std::size_t cc = 0; cc < force_contacts_.size(); ++cc) {
    const int c = force_contacts_[cc];
    for (int a = 0; a < 3; ++a) {
      const double price = g[nx() + 3 * c + a];
      e.cost += price * (w.lambda[k][3 * c + a] - ct.sensitivity_lambda.at(k)[3 * c + a]);
      e.gradient[zl + 3 * static_cast<int>(cc) + a] += price;
    }
  }
}

const std::vector<int>& OcpProblem::parameterDofs() const { return step_->parameterDofs(); }

void OcpProblem::setCouplingRows(std::vector<int> rows) {
  step_->setCouplingRows(std::move(rows));
  coupling_.assign(horizon(), MatX());
  adjoint_.assign(horizon(), MatX());
}

std::vector<int> OcpProblem::pricedRows() const {
  std::vector<int> rows;
  for (int i : step_->pricedRows()) rows.push_back(dofs_[i]);
  return rows;
}

void OcpProblem::consensusTargetGradient(int k, const OcpTrajectory& w, VecX& g) const {
  g.setZero(nz(k));
  forEachTargetTerm(k, w, true, true, [&](int z, double r, double W) { g[z] = W * r; });
}

void OcpProblem::addForceCosts(int k, const OcpTrajectory& w, NodeEvaluation& e) {
  // The regularisation, then the consensus terms: each entry's sum in this order (with
  // fused multiply-adds the order shows in the last bit).
  const ConsensusTerms& ct = consensus_;
  const int zl = 2 * ndof_ + static_cast<int>(own_joints_.size());
  for (std::size_t cc = 0; cc < force_contacts_.size(); ++cc) {
    const int c = force_contacts_[cc];
    const double share = ct.force_share.empty() ? 1.0 : ct.force_share[c];
    for (int a = 0; a < 3; ++a)
      addScalarResidual(e, w.lambda[k][3 * c + a], share * weights_.contact_force,
                        zl + 3 * static_cast<int>(cc) + a);
  }
  forEachTargetTerm(k, w, false, true, [&](int z, double r, double W) { addScalarResidual(e, r, W, z); });
}

void OcpProblem::evaluateNode(int k, const OcpTrajectory& w, NodeEvaluation& e) {
  const int N = horizon(), n = ndof_, nzk = nz(k);
  const int nt = static_cast<int>(own_joints_.size());
  e.cost = 0.0;
  e.gradient.setZero(nzk);
  e.hessian.setZero(nzk, nzk);
  e.dynamics_ok = true;
  RobotData& d = *data_;
  const NodeReference& ref = references_[k];
  int row_count = 0;
  const int slip_rows = weights_.stance_foot_velocity > 0.0 ? 0 : 3;
  if (k < N) {
    for (int c : own_contacts_) row_count += ref.stance[c] ? (k == 0 ? 5 : 6 + slip_rows) : 3;
    for (int c : shared_contacts_) row_count += ref.stance[c] ? 5 : 3;
    for (int t = 0; t < nt; ++t) row_count += model_.bodies[own_joints_[t] + 1].effort < 1e19;
  }
  if (k == N)
    for (int c : own_contacts_) row_count += ref.stance[c] ? 1 + slip_rows : 0;
  for (int t = 0; t < nt && k > 0; ++t) {
    const Body& b = model_.bodies[own_joints_[t] + 1];
    row_count += !(b.lower <= -1e19 && b.upper >= 1e19);
    row_count += b.velocity < 1e19;
  }
  ConstraintRows rows(e, row_count, nzk);
  // A stance foot stays at its height and does not slip (state rows: kinematics of the
  // node computed).
  auto addStanceRows = [&](int c) {
    const int f = contact_frames_[c];
    frameJacobian(model_, d, f, J_);
    frameLinearVelocityDerivative(model_, d, f, dvdq_);
    const Vec3 p = framePlacement(model_, d, f).p;
    const Vec3 vel = frameLinearVelocity(model_, d, f);
    auto height = rows.add(p.z(), ref.foot_positions[c].z(), ref.foot_positions[c].z());
    for (int i = 0; i < n; ++i) height[i] = J_(2, dofs_[i]);
    if (weights_.stance_foot_velocity > 0.0) {
      Jslip_.setZero(3, nzk);
      for (int i = 0; i < n; ++i) {
        Jslip_.col(i) = dvdq_.col(dofs_[i]);
        Jslip_.col(n + i) = J_.block<3, 1>(0, dofs_[i]);
      }
      addResidual(e, vel, Jslip_, Vec3::Constant(weights_.stance_foot_velocity), 0);
    } else {
      for (int a = 0; a < 3; ++a) {
        auto r = rows.add(vel[a], -limits_.slip_tolerance, limits_.slip_tolerance);
        for (int i = 0; i < n; ++i) {
          r[i] = dvdq_(a, dofs_[i]);
          r[n + i] = J_(a, dofs_[i]);
        }
      }
    }
  };
  // Linearised friction pyramid |fx|, |fy| <= mu fz and 0 <= fz <= fmax on the forces at zf.
  auto addFrictionRows = [&](const Vec3& lam, int zf) {
    const double mu = limits_.friction;
    for (int axis = 0; axis < 2; ++axis) {
      for (double sign : {1.0, -1.0}) {
        auto r = rows.add(sign * lam[axis] - mu * lam.z(), -kInf, 0.0);
        r[zf + axis] = sign;
        r[zf + 2] = -mu;
      }
    }
    rows.add(lam.z(), 0.0, limits_.max_normal_force)[zf + 2] = 1.0;
  };

  if (k < N) {
    // Dynamics: defect = x_{k+1} (-) f(x_k, u_k) on the own coordinates.
    tau_own_.resize(nt);
    for (int t = 0; t < nt; ++t) tau_own_[t] = w.tau[k][own_joints_[t]];
    const VecX none;
    EulerStep& st = *step_;
    e.dynamics_ok =
        st.compute(d, w.q[k], w.v[k], tau_own_, w.lambda[k], w.a.empty() ? none : w.a[k], dt_[k], true);
    VecX& dq = dq_node_;
    model_.difference(st.qNext(), w.q[k + 1], dq);
    e.defect.resize(2 * n);
    for (int i = 0; i < n; ++i) {
      e.defect[i] = dq[dofs_[i]];
      e.defect[n + i] = w.v[k + 1][dofs_[i]] - st.vNext()[dofs_[i]];
    }
    // d defect / d x_{k+1} and d defect / d f: identities but for the base rotation.
    e.defect_next.setIdentity(2 * n, 2 * n);
    e.defect_z.resize(2 * n, nzk);
    e.defect_z.leftCols(2 * n) = -st.Fx();
    e.defect_z.rightCols(nu()) = -st.Fu();
    if (parameter_jacobians_) {
      defect_p_.resize(N);
      if (e.dynamics_ok) {
        st.computeParameterDerivatives(d, w.lambda[k], dt_[k]);
        defect_p_[k] = -st.Fp();
      } else {
        defect_p_[k].setZero(2 * n, 3 * static_cast<int>(st.parameterDofs().size()));
      }
    }
    if (!coupling_.empty()) {
      coupling_[k] = st.coupling();
      adjoint_[k] = st.adjoint();
      if (!e.dynamics_ok) {
        coupling_[k].setZero();
        adjoint_[k].setZero();
      }
    }
    if (nbase_ > 0) {
      const Vec3 r = e.defect.segment<3>(3);
      e.defect_next.block<3, 3>(3, 3) = rightJacobianInverseSO3(r);
      const Mat3 jl = rightJacobianInverseSO3(-r);
      rows3_.noalias() = jl * e.defect_z.middleRows(3, 3);
      e.defect_z.middleRows(3, 3) = rows3_;
      if (parameter_jacobians_) {
        parameter_rows3_.noalias() = jl * defect_p_[k].middleRows(3, 3);
        defect_p_[k].middleRows(3, 3) = parameter_rows3_;
      }
      if (!coupling_.empty()) {  // defect_p = -T Fp, T = jl on the rotation rows
        adjoint_cols3_.noalias() = adjoint_[k].middleCols(3, 3) * jl.transpose();
        adjoint_[k].middleCols(3, 3) = adjoint_cols3_;
      }
    }
  } else {
    forwardKinematics(model_, d, w.q[k], w.v[k]);
  }

  addStateCosts(k, w, e, k < N ? 1.0 : weights_.terminal_scale);
  addConsensusCosts(k, w, e);
  addSensitivityCost(k, w, e);

  if (k < N) {
    // Control regularisation.
    const int zt = 2 * n, zl = 2 * n + nt;
    for (int t = 0; t < nt; ++t) addScalarResidual(e, w.tau[k][own_joints_[t]], weights_.torque, zt + t);
    addForceCosts(k, w, e);

    // Contacts: stance feet stay at their height, do not slip, push inside the friction
    // pyramid; swing feet carry no force.
    for (std::size_t cc = 0; cc < own_contacts_.size(); ++cc) {
      const int c = own_contacts_[cc];
      const int zf = zl + 3 * static_cast<int>(cc);
      const Vec3 lam = w.lambda[k].segment<3>(3 * c);
      if (ref.stance[c] && k == 0) {
        // The initial state is fixed by the measurement: state-only constraints there
        // would be redundant with it (or infeasible); only the forces are constrained.
        addFrictionRows(lam, zf);
      } else if (ref.stance[c]) {
        addStanceRows(c);
        addFrictionRows(lam, zf);
      } else {
        for (int a = 0; a < 3; ++a) rows.add(lam[a], 0.0, 0.0)[zf + a] = 1.0;
      }
    }
    // Shared contacts: their owner keeps the feet in place; here only the forces' pyramid.
    for (std::size_t cc = 0; cc < shared_contacts_.size(); ++cc) {
      const int c = shared_contacts_[cc];
      const int zf = zl + 3 * static_cast<int>(own_contacts_.size() + cc);
      const Vec3 lam = w.lambda[k].segment<3>(3 * c);
      if (ref.stance[c])
        addFrictionRows(lam, zf);
      else
        for (int a = 0; a < 3; ++a) rows.add(lam[a], 0.0, 0.0)[zf + a] = 1.0;
    }
    for (int t = 0; t < nt; ++t) {
      const double e_lim = model_.bodies[own_joints_[t] + 1].effort;
      if (e_lim >= 1e19) continue;
      rows.add(w.tau[k][own_joints_[t]], -e_lim, e_lim)[zt + t] = 1.0;
    }
  } else {
    // The last state too: without these rows the plan ends with stance legs jerked by
    // their last contact forces (nothing holds the feet at node N), an artefact that the
    // other subsystems see through the joint accelerations they take as parameters.
    for (int c : own_contacts_)
      if (ref.stance[c]) addStanceRows(c);
  }
  for (int t = 0; t < nt && k > 0; ++t) {
    const Body& b = model_.bodies[own_joints_[t] + 1];
    if (b.lower <= -1e19 && b.upper >= 1e19) continue;
    rows.add(w.q[k][b.idx_q], b.lower, b.upper)[nbase_ + t] = 1.0;
  }
  // The joints' velocity limits (the URDF's, or the problem's [limits] velocity).
  for (int t = 0; t < nt && k > 0; ++t) {
    const Body& b = model_.bodies[own_joints_[t] + 1];
    if (b.velocity >= 1e19) continue;
    rows.add(w.v[k][b.idx_v], -b.velocity, b.velocity)[n + nbase_ + t] = 1.0;
  }
  if (rows.count() != row_count) throw std::logic_error("OcpProblem: constraint row count mismatch");
}

void OcpProblem::evaluate(const OcpTrajectory& w, OcpEvaluation& out) {
  const int N = horizon(), n = ndof_;
  if (references_.empty()) throw std::logic_error("OcpProblem::evaluate: set the references first");
  out.nodes.resize(N + 1);
  out.cost = 0.0;
  for (int k = 0; k <= N; ++k) {
    evaluateNode(k, w, out.nodes[k]);
    out.cost += out.nodes[k].cost;
  }
  VecX& dq = dq_node_;
  model_.difference(q0_, w.q[0], dq);
  out.initial_defect.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    out.initial_defect[i] = dq[dofs_[i]];
    out.initial_defect[n + i] = w.v[0][dofs_[i]] - v0_[dofs_[i]];
  }
  out.initial_defect_z.setIdentity(2 * n, 2 * n);
  if (nbase_ > 0)
    out.initial_defect_z.block<3, 3>(3, 3) = rightJacobianInverseSO3(out.initial_defect.segment<3>(3));
}

void OcpProblem::retract(OcpTrajectory& w, const std::vector<VecX>& dz, double alpha) const {
  const int N = horizon(), n = ndof_, nt = static_cast<int>(own_joints_.size());
  VecX& dq_full = retract_dq_;
  dq_full.resize(model_.nv);
  for (int k = 0; k <= N; ++k) {
    dq_full.setZero();
    for (int i = 0; i < n; ++i) {
      dq_full[dofs_[i]] = alpha * dz[k][i];
      w.v[k][dofs_[i]] += alpha * dz[k][n + i];
    }
    model_.integrate(w.q[k], dq_full, retract_q_);
    w.q[k] = retract_q_;
    if (k == N) break;
    for (int t = 0; t < nt; ++t) w.tau[k][own_joints_[t]] += alpha * dz[k][2 * n + t];
    for (std::size_t c = 0; c < force_contacts_.size(); ++c)
      w.lambda[k].segment<3>(3 * force_contacts_[c]) += alpha * dz[k].segment<3>(2 * n + nt + 3 * c);
  }
}

void OcpProblem::rollout(OcpTrajectory& w, int from) {
  const int N = horizon(), nt = static_cast<int>(own_joints_.size());
  VecX& tau_own = tau_own_;  // the evaluation's scratch: a shift allocates nothing
  tau_own.resize(nt);
  const VecX none;
  for (int k = std::max(0, from); k < N; ++k) {
    for (int t = 0; t < nt; ++t) tau_own[t] = w.tau[k][own_joints_[t]];
    EulerStep& st = *step_;
    if (!st.compute(*data_, w.q[k], w.v[k], tau_own, w.lambda[k], w.a.empty() ? none : w.a[k], dt_[k], false))
      return;  // leave the rest as it is: the solver will see the defect
    VecX& dq = dq_node_;
    model_.difference(w.q[k + 1], st.qNext(), dq);
    VecX& dq_own = retract_dq_;
    dq_own.setZero(model_.nv);
    for (int d : dofs_) {
      dq_own[d] = dq[d];
      w.v[k + 1][d] = st.vNext()[d];
    }
    model_.integrate(w.q[k + 1], dq_own, retract_q_);
    w.q[k + 1] = retract_q_;
  }
}

OcpTrajectory OcpProblem::constantTrajectory(const VecX& q, const VecX& v) const {
  const int N = horizon();
  OcpTrajectory w;
  w.q.assign(N + 1, q);
  w.v.assign(N + 1, v);
  w.tau.assign(N, VecX::Zero(model_.nj));
  w.lambda.assign(N, VecX::Zero(3 * contact_frames_.size()));
  for (int k = 0; k < N; ++k) {
    int stance = 0;
    for (std::size_t c = 0; c < contact_frames_.size(); ++c)
      stance += references_.empty() || references_[k].stance[c];
    for (std::size_t c = 0; c < contact_frames_.size(); ++c)
      if ((references_.empty() || references_[k].stance[c]) && stance > 0)
        w.lambda[k][3 * c + 2] = -model_.gravity.z() * model_.totalMass() / stance;
  }
  return w;
}

}  // namespace dwmpc
