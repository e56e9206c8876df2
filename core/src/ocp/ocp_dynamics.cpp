// A node's dynamics defect x_{k+1} (-) f(x_k, u_k) on the own coordinates, with its
// Jacobians (and, when asked, the parameters' Jacobians and the coupling blocks the
// consensus engine prices the exchanged sensitivities with).
#include <dwmpc/ocp/ocp_problem.hpp>

namespace dwmpc {

void OcpProblem::addDynamics(int k, const OcpTrajectory& w, NodeEvaluation& e) {
  const int N = horizon(), n = ndof_, nzk = nz(k);
  const int nt = static_cast<int>(own_joints_.size());
  RobotData& d = *data_;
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

}  // namespace dwmpc
