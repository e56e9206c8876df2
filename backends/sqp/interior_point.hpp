#pragma once
// The primal-dual interior-point treatment of the inequalities: which rows are equalities
// and which inequalities, the slacks and bound duals of the inequalities and their steps,
// and interior-point iterations on the QP of one linearisation.

#include "sqp_workspace.hpp"

namespace dwmpc::sqp {

/// Splits each node's path constraints into equalities and inequalities (and equalities
/// that fix one control variable); (re)starts slacks where the split changed or no warm
/// start exists; sizes the equality multipliers.
void partition(SqpWorkspace& ws, const OcpEvaluation& e);

/// Slack and dual steps from the nodes' primal steps dz; the largest steps that keep them
/// interior (fraction to the boundary max(0.99, 1 - mu)).
void slackSteps(SqpWorkspace& ws, const OcpEvaluation& e, double& alpha_primal, double& alpha_dual);

/// Moves slacks, duals and multipliers by the accepted step lengths.
void acceptSlacks(SqpWorkspace& ws, double alpha_primal, double alpha_dual);

/// Interior-point iterations on the QP of linearisation e. On entry the nodes hold the
/// first step (dz, ds, dzl, dzu) and its step lengths; on exit dz_total is the
/// accumulated QP step and slacks and multipliers are those of the QP iterate.
void solveQp(SqpWorkspace& ws, const OcpEvaluation& e, std::vector<VecX>& dz_total, double& alpha_p,
             double& alpha_d, int iterations, double regularization);

}  // namespace dwmpc::sqp
