#pragma once
// What evaluating an OcpProblem writes besides its result (Pinocchio's Model/Data split):
// the kinematics, the step with its derivatives, the per-node outputs the consensus
// engine reads, and scratch. The problem is only read while it is evaluated into data of
// its own, so threads that each hold one evaluate the same problem at once.

#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/model/robot_data.hpp>
#include <dwmpc/util/kept_storage.hpp>
#include <memory>
#include <vector>

namespace dwmpc {

class OcpProblem;

struct OcpData {
  /// For problem as configured now (its coupling rows included): make it after them.
  explicit OcpData(const OcpProblem& problem);

  std::unique_ptr<EulerStep> step;
  RobotData robot;
  // One set serves every node: nodes are evaluated one after another, and nothing reads a
  // node's kinematics or step after its evaluation. One per node (about 55 KB each, 2.7 MB
  // over 50 nodes) made every evaluation stream them through the cache, where the
  // solver's own data compete (docs/benchmarks.md).
  MatX J, Jq, dvdq;
  KeptMatrix Jslip;                            // one column per variable of the node: fewer at node N
  MatX rows3, parameter_rows3, adjoint_cols3;  // the base rotation's rows and columns, one per
                                               // shape (a shared one would be reallocated)
  VecX tau_own, dq_node;
  std::vector<int> node_term_rows;  // each node term's rows at the node being evaluated
  // Per node k < N, at the last evaluation (see OcpProblem::defectParameterJacobians,
  // couplingBlocks, defectAdjoints).
  std::vector<MatX> defect_p, coupling, adjoint;
};

}  // namespace dwmpc
