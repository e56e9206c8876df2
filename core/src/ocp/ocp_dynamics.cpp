// A node's dynamics defect x_{k+1} (-) f(x_k, u_k) on the own coordinates, with its
// Jacobians (and, when asked, the parameters' Jacobians and the coupling blocks the
// consensus engine prices the exchanged sensitivities with).
#include <dwmpc/ocp/ocp_problem.hpp>

namespace dwmpc {

void OcpProblem::addDynamics(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e) const {
  const int N = horizon(), n = ndof_, nzk = nz(k);
  const int nt = static_cast<int>(own_joints_.size());
  RobotData& d = data.robot;
  VecX& tau_own = data.tau_own;
  // Dynamics: defect = x_{k+1} (-) f(x_k, u_k) on the own coordinates.
  tau_own.resize(nt);
  for (int t = 0; t < nt; ++t) tau_own[t] = w.tau[k][own_joints_[t]];
  const VecX none;
  EulerStep& st = *data.step;
  e.dynamics_ok =
      st.compute(d, w.q[k], w.v[k], tau_own, w.lambda[k], w.a.empty() ? none : w.a[k], dt_[k], true);
  VecX& dq = data.dq_node;
  std::vector<MatX>&defect_p = data.defect_p, &coupling = data.coupling, &adjoint = data.adjoint;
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
    defect_p.resize(N);
    if (e.dynamics_ok) {
      st.computeParameterDerivatives(d, w.lambda[k], dt_[k]);
      defect_p[k] = -st.Fp();
    } else {
      defect_p[k].setZero(2 * n, 3 * static_cast<int>(st.parameterDofs().size()));
    }
  }
  if (!coupling.empty()) {
    coupling[k] = st.coupling();
    adjoint[k] = st.adjoint();
    if (!e.dynamics_ok) {
      coupling[k].setZero();
      adjoint[k].setZero();
    }
  }
  if (nbase_ > 0) {
    const Vec3 r = e.defect.segment<3>(3);
    e.defect_next.block<3, 3>(3, 3) = rightJacobianInverseSO3(r);
    const Mat3 jl = rightJacobianInverseSO3(-r);
    data.rows3.noalias() = jl * e.defect_z.middleRows(3, 3);
    e.defect_z.middleRows(3, 3) = data.rows3;
    if (parameter_jacobians_) {
      data.parameter_rows3.noalias() = jl * defect_p[k].middleRows(3, 3);
      defect_p[k].middleRows(3, 3) = data.parameter_rows3;
    }
    if (!coupling.empty()) {  // defect_p = -T Fp, T = jl on the rotation rows
      data.adjoint_cols3.noalias() = adjoint[k].middleCols(3, 3) * jl.transpose();
      adjoint[k].middleCols(3, 3) = data.adjoint_cols3;
    }
  }
}

const std::vector<int>& OcpProblem::parameterDofs() const { return data_->step->parameterDofs(); }

void OcpProblem::setCouplingRows(std::vector<int> rows) {
  coupling_rows_ = std::move(rows);
  data_ = std::make_unique<OcpData>(*this);  // the problem's own data follows its configuration
}

std::vector<int> OcpProblem::pricedRows() const {
  std::vector<int> rows;
  for (int i : data_->step->pricedRows()) rows.push_back(dofs_[i]);
  return rows;
}

}  // namespace dwmpc
