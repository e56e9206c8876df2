#include <algorithm>
#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>
#include <dwmpc/algorithms/rnea_derivatives.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/util/index_range.hpp>
#include <dwmpc/util/small_dense.hpp>
#include <numeric>

namespace dwmpc {

EulerStep::EulerStep(const RobotModel& model, std::vector<int> contact_frames)
    : EulerStep(model, contact_frames, indexRange(model.nj),
                indexRange(static_cast<int>(contact_frames.size()))) {}

EulerStep::EulerStep(const RobotModel& model, std::vector<int> contact_frames, std::vector<int> own_joints,
                     std::vector<int> own_contacts, bool own_base)
    : model_(model),
      contact_frames_(std::move(contact_frames)),
      own_joints_(std::move(own_joints)),
      own_contacts_(std::move(own_contacts)) {
  for (int j : own_joints_)
    if (j < 0 || j >= model.nj) throw ModelError(model.source + ": joint index out of range in subsystem");
  for (int c : own_contacts_)
    if (c < 0 || c >= static_cast<int>(contact_frames_.size()))
      throw ModelError(model.source + ": contact index out of range in subsystem");
  nbase_ = own_base ? model.nbase_v : 0;
  for (int k = 0; k < nbase_; ++k) dofs_.push_back(k);
  for (int j : own_joints_) dofs_.push_back(model.nbase_v + j);
  for (int d = 0; d < model.nv; ++d)
    if (std::find(dofs_.begin(), dofs_.end(), d) == dofs_.end()) params_.push_back(d);
  // A coordinate moves the own rows only if its body and an own body lie on one path to
  // the root (one is in the other's subtree): the arm's rows do not see the legs.
  auto body = [&](int d) { return d < model.nbase_v ? 0 : d - model.nbase_v + 1; };
  auto related = [&](int a, int b) {
    const auto in = [&](int x, int root) { return x >= root && x < model.bodies[root].subtree_end; };
    return in(a, b) || in(b, a);
  };
  for (int p : params_) {
    bool moves = false;
    for (int d : dofs_) moves = moves || related(body(p), body(d));
    param_moves_own_.push_back(moves);
  }
  std::vector<int> parameter_bodies;  // what moves the own rows from outside: the parameter
  for (int p : params_) parameter_bodies.push_back(body(p));  // coordinates and the forces
  for (std::size_t c = 0; c < contact_frames_.size(); ++c)    // of the contacts not owned here
    if (std::find(own_contacts_.begin(), own_contacts_.end(), static_cast<int>(c)) == own_contacts_.end())
      parameter_bodies.push_back(model.frames[contact_frames_[c]].body);
  for (std::size_t i = 0; i < dofs_.size(); ++i) {
    bool moved = false;
    for (int b : parameter_bodies) moved = moved || related(b, body(dofs_[i]));
    if (moved) priced_rows_.push_back(static_cast<int>(i));
  }
  const int n = ndof();
  q_next_ = VecX::Zero(model.nq);
  v_next_ = VecX::Zero(model.nv);
  dq_ = VecX::Zero(model.nv);
  a_ = VecX::Zero(model.nv);
  rhs_ = VecX::Zero(n);
  M_dd_ = MatX::Zero(n, n);
  Jc_ = MatX::Zero(3 * contact_frames_.size(), model.nv);
  dtau_ = MatX::Zero(n, 2 * n + 3 * own_contacts_.size());
  da_ = MatX::Zero(n, 2 * n + nu());
  Minv_ = MatX::Zero(n, n);
  L_ = MatX::Zero(n, n);
  a_dd_ = VecX::Zero(n);
  rot_rows_ = MatX::Zero(3, std::max(2 * n, nu()));
  Fx_ = MatX::Zero(2 * n, 2 * n);
  Fu_ = MatX::Zero(2 * n, nu());
  // Storage sized by a first factorisation: LLT(Index) leaves its status uninitialised.
  llt_.compute(MatX::Identity(n, n));
}

// One function, in the order of the derivation (design-notes section 1): the step and its
// derivatives share the factorisation, the sweeps and the scratch, and this is the hot path.
bool EulerStep::compute(RobotData& data, const VecX& q, const VecX& v, const VecX& tau, const VecX& lambda,
                        const VecX& a_other, double dt, bool with_derivatives) {
  const int n = ndof();
  const int nbv = nbase_;
  forwardKinematics(model_, data, q, v);
  detail::crbaPass(model_, data);

  // Own accelerations from the own rows, the others' accelerations as parameters.
  if (a_other.size() == model_.nv)
    a_ = a_other;
  else
    a_.setZero();
  for (int d : dofs_) a_[d] = 0.0;
  detail::rneaPass(model_, data, v, a_, contact_frames_, lambda);
  for (int i = 0; i < n; ++i) {
    rhs_[i] = -data.tau[dofs_[i]];
    for (int jj = 0; jj < n; ++jj) M_dd_(i, jj) = data.M(dofs_[i], dofs_[jj]);
  }
  for (std::size_t j = 0; j < own_joints_.size(); ++j) rhs_[nbv + j] += tau[j];
  if (with_derivatives) {
    // M_DD^-1 serves the accelerations and all their derivatives below.
    if (!choleskyInverse(M_dd_, L_, Minv_)) return false;
    a_dd_.noalias() = Minv_ * rhs_;
  } else {
    llt_.compute(M_dd_);
    if (llt_.info() != Eigen::Success) return false;
    a_dd_ = rhs_;
    llt_.solveInPlace(a_dd_);
  }
  for (int i = 0; i < n; ++i) a_[dofs_[i]] = a_dd_[i];
  if (!a_.allFinite()) return false;

  v_next_ = v + dt * a_;
  dq_ = dt * v_next_;
  model_.integrate(q, dq_, q_next_);
  if (!with_derivatives) return true;

  // Inverse-dynamics derivatives at the true accelerations, own columns only. The base
  // rotation's position columns come from rotation invariance (M and tau are at hand):
  // their sweep over the whole tree was most of a leg subsystem's derivative cost.
  detail::rneaPass(model_, data, v, a_, contact_frames_, lambda);
  contactJacobian(model_, data, contact_frames_, Jc_);
  for (int k : dofs_) {
    const bool base_rotation = model_.base == BaseType::Floating && k >= 3 && k < 6;
    detail::rneaDerivativeColumn(model_, data, k, contact_frames_, lambda, !base_rotation);
    if (base_rotation) detail::baseRotationPositionColumn(data, k, a_, Jc_, lambda);
  }

  // da/d(q, v, tau, lambda) = M_DD^-1 [-dID/dq, -dID/dv, S, Jc^T] on the own rows.
  // With M_DD^-1 formed, the torque columns are its columns and the rest is one product
  // (several times cheaper at these sizes than a blocked triangular solve).
  const int nt = static_cast<int>(own_joints_.size());
  for (int i = 0; i < n; ++i) {
    for (int jj = 0; jj < n; ++jj) {
      dtau_(i, jj) = -data.dtau_dq(dofs_[i], dofs_[jj]);
      dtau_(i, n + jj) = -data.dtau_dv(dofs_[i], dofs_[jj]);
    }
  }
  for (std::size_t c = 0; c < own_contacts_.size(); ++c)
    for (int i = 0; i < n; ++i)
      for (int r = 0; r < 3; ++r) dtau_(i, 2 * n + 3 * c + r) = Jc_(3 * own_contacts_[c] + r, dofs_[i]);
  da_.leftCols(2 * n + 3 * own_contacts_.size()).noalias() = Minv_ * dtau_;
  da_.rightCols(nt) = Minv_.middleCols(nbv, nt);

  // v+ = v + dt a
  auto dv_dq = Fx_.block(n, 0, n, n);
  auto dv_dv = Fx_.block(n, n, n, n);
  dv_dq = dt * da_.leftCols(n);
  dv_dv = dt * da_.middleCols(n, n);
  dv_dv.diagonal().array() += 1.0;
  Fu_.block(n, 0, n, nt) = dt * da_.rightCols(nt);
  Fu_.block(n, nt, n, nu() - nt) = dt * da_.middleCols(2 * n, nu() - nt);

  // q+ = q (+) dt v+: identity on R^n coordinates, SO(3) Jacobians on the base rotation.
  Fx_.topRows(n) = dt * Fx_.bottomRows(n);
  Fu_.topRows(n) = dt * Fu_.bottomRows(n);
  if (nbv > 0) {
    const Vec3 w = dt * v_next_.segment<3>(3);
    const Mat3 Jr = rightJacobianSO3(w);
    rot_rows_.leftCols(2 * n).noalias() = Jr * Fx_.block(3, 0, 3, 2 * n);
    Fx_.block(3, 0, 3, 2 * n) = rot_rows_.leftCols(2 * n);
    rot_rows_.leftCols(nu()).noalias() = Jr * Fu_.block(3, 0, 3, nu());
    Fu_.block(3, 0, 3, nu()) = rot_rows_.leftCols(nu());
    Fx_.block<3, 3>(3, 3) += expSO3(w).transpose() - Mat3::Identity();
  }
  for (int i = 0; i < n; ++i) Fx_(i, i) += 1.0;

  if (coupling_on_) {
    for (std::size_t r = 0; r < coupling_rows_.size(); ++r) {
      const int row = coupling_rows_[r];
      for (int c = 0; c < n; ++c) {
        coupling_(r, c) = data.dtau_dq(row, dofs_[c]);
        coupling_(r, n + c) = data.dtau_dv(row, dofs_[c]);
        coupling_(r, 2 * n + c) = data.M(row, dofs_[c]);
      }
      for (std::size_t c = 0; c < own_contacts_.size(); ++c)  // ID - Jc^T lambda = S tau
        for (int a = 0; a < 3; ++a) coupling_(r, 3 * n + 3 * c + a) = -Jc_(3 * own_contacts_[c] + a, row);
    }
    // Fp's rows: v+ = dt M_DD^-1 (.), q+ = dt Jr (v+ rows); M_DD^-1 is symmetric.
    for (std::size_t r = 0; r < priced_rows_.size(); ++r) {
      const int i = priced_rows_[r];
      adjoint_.row(r).tail(n) = dt * Minv_.row(i);
      adjoint_.row(r).head(n) = dt * adjoint_.row(r).tail(n);
    }
    if (nbv > 0) {
      const Mat3 Jr = rightJacobianSO3(dt * v_next_.segment<3>(3));
      adjoint_cols3_.noalias() = adjoint_.middleCols(3, 3) * Jr.transpose();
      adjoint_.middleCols(3, 3) = adjoint_cols3_;
    }
  }
  return true;
}

void EulerStep::setCouplingRows(std::vector<int> rows) {
  for (int r : rows)
    if (r < 0 || r >= model_.nv) throw ModelError(model_.source + ": coupling row out of range");
  coupling_on_ = true;
  coupling_rows_ = std::move(rows);
  coupling_.setZero(static_cast<int>(coupling_rows_.size()),
                    3 * ndof() + 3 * static_cast<int>(own_contacts_.size()));
  adjoint_.setZero(static_cast<int>(priced_rows_.size()), 2 * ndof());
}

void EulerStep::computeParameterDerivatives(RobotData& data, const VecX& lambda, double dt) {
  // The own rows of M a + ID(q, v) = S tau + Jc^T lambda with a_P, q_P and v_P moved:
  // da_D/d(q_P, v_P, a_P) = -M_DD^-1 [dID_D/dq_P, dID_D/dv_P, M_DP]. compute() left the
  // rnea pass at the true accelerations and M_DD^-1 in place.
  const int n = ndof(), np = static_cast<int>(params_.size());
  dtau_p_.resize(n, 3 * np);
  dtau_p_.setZero();
  for (int c = 0; c < np; ++c) {
    if (!param_moves_own_[c]) continue;  // a structural zero column
    const int p = params_[c];
    detail::rneaDerivativeColumn(model_, data, p, contact_frames_, lambda, true);
    for (int i = 0; i < n; ++i) {
      dtau_p_(i, c) = -data.dtau_dq(dofs_[i], p);
      dtau_p_(i, np + c) = -data.dtau_dv(dofs_[i], p);
      dtau_p_(i, 2 * np + c) = -data.M(dofs_[i], p);
    }
  }
  Fp_.resize(2 * n, 3 * np);
  Fp_.bottomRows(n).noalias() = dt * (Minv_ * dtau_p_);  // v+ = v + dt a
  Fp_.topRows(n) = dt * Fp_.bottomRows(n);               // q+ = q (+) dt v+
  if (nbase_ > 0) {
    const Mat3 Jr = rightJacobianSO3(dt * v_next_.segment<3>(3));
    parameter_rows3_.noalias() = Jr * Fp_.middleRows(3, 3);
    Fp_.middleRows(3, 3) = parameter_rows3_;
  }
}

}  // namespace dwmpc
