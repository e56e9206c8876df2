#pragma once
// Semi-implicit Euler step of a whole robot or of one subsystem, and its exact Jacobians.
//
//   v+ = v + dt a,   q+ = q (+) dt v+
//
// The system's own accelerations a_D solve the rows D of
//   M(q) a + b(q, v) - Jc(q)^T lambda = S tau
// while the other coordinates' accelerations a_O are parameters. D = every coordinate
// is the whole-body step; D = floating base + one leg pair is the paper's subsystem, with
// the whole-body M and b at the full configuration and the other joints' state held
// fixed. One code path serves both, so the centralised problem is the one-subsystem case.

#include <dwmpc/model/robot_data.hpp>

namespace dwmpc {

class EulerStep {
 public:
  /// The whole body: every joint and every contact.
  EulerStep(const RobotModel& model, std::vector<int> contact_frames);
  /// A subsystem: own_joints are indices 0..nj-1 of its joints, own_contacts indices into
  /// contact_frames of the forces it owns (an arm owns none). Without own_base the base
  /// moves with its accelerations in a_other, like the other joints: a manipulator on a
  /// prescribed moving base.
  EulerStep(const RobotModel& model, std::vector<int> contact_frames, std::vector<int> own_joints,
            std::vector<int> own_contacts, bool own_base = true);

  /// q (nq) and v (nv) are full; tau holds the own joints' torques; lambda all contacts'
  /// forces (3 per contact, world frame; the others' act as parameters); a_other (nv)
  /// the other coordinates' accelerations (own entries ignored; empty means zero).
  /// Returns false when the step is undefined (mass matrix not positive definite, or
  /// non-finite accelerations); the outputs are then unspecified.
  bool compute(RobotData& data, const VecX& q, const VecX& v, const VecX& tau, const VecX& lambda,
               const VecX& a_other, double dt, bool with_derivatives);
  /// After compute(..., with_derivatives = true) on the same data: Fp() at that point.
  /// Costs one tree sweep per parameter coordinate that can move the own rows (one on a
  /// path to the root with an own body; the rest are structural zeros).
  void computeParameterDerivatives(RobotData& data, const VecX& lambda, double dt);

  /// The factors of Fp that cost no extra sweep, for pricing across subsystems. With rows
  /// R set (full velocity indices; may be empty), compute(..., true) keeps
  ///   coupling() = [dID_R/dq_D, dID_R/dv_D, M_RD, -Jc_R^T]   (|R| x (3 ndof + 3 own contacts))
  /// over the own coordinates D and contact forces: how the own motion and forces move the
  /// rows R of another subsystem's dynamics. And with S = pricedRows(), the own rows that
  /// parameters (coordinates, or the forces of contacts not owned) move,
  ///   adjoint() = rows S of C^T, where Fp = C [-dtau_P]   (|S| x 2 ndof)
  /// so that Fp^T nu = [dID_S/dq_P, dID_S/dv_P, M_SP]^T adjoint() nu (and likewise with
  /// -Jc_S^T for a parameter force): another subsystem's coupling() gives the rest, at its
  /// own point (equal at consensus).
  void setCouplingRows(std::vector<int> rows);
  /// Positions in dofs() of the own rows some parameter can move (the base for a leg pair).
  const std::vector<int>& pricedRows() const { return priced_rows_; }
  const MatX& coupling() const { return coupling_; }
  const MatX& adjoint() const { return adjoint_; }

  int ndof() const { return static_cast<int>(dofs_.size()); }
  int nbase() const { return nbase_; }  // own base coordinates: 6 (floating, own) or 0
  int nu() const { return static_cast<int>(own_joints_.size() + 3 * own_contacts_.size()); }
  const std::vector<int>& dofs() const { return dofs_; }
  const std::vector<int>& ownJoints() const { return own_joints_; }
  const std::vector<int>& ownContacts() const { return own_contacts_; }
  const std::vector<int>& contactFrames() const { return contact_frames_; }

  const VecX& qNext() const { return q_next_; }    // full nq; others advanced with their a_other
  const VecX& vNext() const { return v_next_; }    // full nv
  const VecX& acceleration() const { return a_; }  // full nv
  /// d(dq+, v+)/d(dq, v) over the own coordinates (tangent space), 2 ndof x 2 ndof.
  const MatX& Fx() const { return Fx_; }
  /// d(dq+, v+)/d(tau_own, lambda_own), 2 ndof x nu.
  const MatX& Fu() const { return Fu_; }
  /// The coordinates that are parameters here (the others' joints, and the base without
  /// own_base), ascending in the full velocity vector.
  const std::vector<int>& parameterDofs() const { return params_; }
  /// d(dq+, v+)/d(dq_P, v_P, a_P) over the parameter coordinates P (tangent space for
  /// positions), 2 ndof x 3 |P|: how the others' motion moves this subsystem's step.
  const MatX& Fp() const { return Fp_; }

 private:
  const RobotModel& model_;
  std::vector<int> contact_frames_, own_joints_, own_contacts_, dofs_, params_;
  std::vector<bool> param_moves_own_;  // per parameter: can it move the own rows at all
  std::vector<int> priced_rows_, coupling_rows_;
  bool coupling_on_ = false;
  int nbase_ = 0;
  VecX q_next_, v_next_, dq_, a_, rhs_, a_dd_;
  MatX M_dd_, Minv_, L_, Jc_, dtau_, da_, Fx_, Fu_, rot_rows_, dtau_p_, Fp_, coupling_, adjoint_;
  MatX adjoint_cols3_, parameter_rows3_;  // scratch: the rotated columns of adjoint_, rows of Fp_
  Eigen::LLT<MatX> llt_;
};

}  // namespace dwmpc
