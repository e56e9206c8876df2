#pragma once
// The linear algebra of one SQP step. The interior-point terms are condensed into each
// node's Hessian; variables fixed by a row of their own are eliminated; the equality-
// constrained subproblem is reduced to the Schur complement of the dynamics and node
// equalities, Y = A H^-1 A^T, which is block tridiagonal and positive definite and is
// factorised by a SchurFactor; the step is refined on the condensed system.

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

/// Equality rows of group k on z_k (A) and their residuals (r).
void assembleEqualities(SqpWorkspace& ws, int k, const OcpEvaluation& e);

/// Condensed node Hessians and gradients with the barrier terms, and their factors; false
/// when a node's Hessian is not positive definite.
bool condense(SqpWorkspace& ws, const OcpEvaluation& e, double regularization);

/// Factorises Y (unless `factorize` is false: it is factorised already) and solves for the
/// step (the nodes' dz, the fixed rows' multipliers) and the new equality multipliers
/// nu_new; false when Y is not positive definite or the solve failed.
bool solveCondensedKkt(SqpWorkspace& ws, const OcpEvaluation& e, bool factorize = true);

/// The kept linearisation solved again after its gradient moved by delta_g (reordered,
/// per node): the system is linear, so the new step is the kept one plus the solution for
/// delta_g alone. That solution is small, so the kept step's accuracy carries over and
/// refinement rarely needs a round (a solve from scratch needs one in most steps).
bool resolveCondensedKkt(SqpWorkspace& ws, const OcpEvaluation& e, const std::vector<KeptVector>& delta_g);

}  // namespace dwmpc::sqp
