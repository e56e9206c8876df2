#pragma once
// The OCP as one flat NLP, for general-purpose backends (Ipopt's TNLP, NLopt): variables
// w = (z_0, ..., z_N), the tangent offsets at the evaluation point; constraints
// lower <= g(w) <= upper stacked as: the initial-state defect (= 0), then per node its
// path constraints and its dynamics defects (= 0). Jacobian and the Gauss-Newton Hessian
// of the cost are sparse (the Hessian is block diagonal); structure-exploiting backends
// use the node blocks of OcpEvaluation directly instead.

#include <Eigen/SparseCore>
#include <dwmpc/solver/stage_nlp.hpp>

namespace dwmpc {

struct FlatNlp {
  int variables = 0;
  std::vector<int> node_offset;  // first variable of each node, N + 2 entries (last = total)
  double cost = 0.0;
  VecX gradient;
  Eigen::SparseMatrix<double> hessian;  // symmetric, both triangles stored
  VecX g, lower, upper;
  Eigen::SparseMatrix<double> jacobian;  // rows of g by variables
};

/// Flattens an evaluation of `problem` (all node blocks must be present).
void flatten(const StageNlp& problem, const OcpEvaluation& evaluation, FlatNlp& out);

}  // namespace dwmpc
