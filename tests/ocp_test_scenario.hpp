#pragma once
// The OCP tests' set-up: the quadruped with arm at random states near references with a
// mixed contact schedule, the hind-pair subsystem, and the derivative checks against
// finite differences through the problem's own retraction.
#include <Eigen/Eigenvalues>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <functional>
#include <random>

#include "test_helpers.hpp"

namespace dwmpc::ocp_test {

struct Scenario {
  Scenario() : model(loadUrdf(test::robotPath("quadruped_arm"))) {
    for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) feet.push_back(model.frameId(f));
  }
  /// References with a mixed contact schedule and a trajectory near them, randomised.
  void prepare(OcpProblem& ocp, OcpTrajectory& w, std::mt19937& rng) const {
    const int N = ocp.horizon();
    std::vector<NodeReference> refs(N + 1);
    for (int k = 0; k <= N; ++k) {
      NodeReference& r = refs[k];
      r.base_position = Vec3(0.1 * k, 0.02, 0.35);
      r.base_orientation = Quat(Eigen::AngleAxisd(0.1, Vec3::UnitZ()));
      r.base_linear_velocity = Vec3(0.3, 0, 0);
      r.joint_positions = VecX::Constant(model.nj, 0.3);
      r.stance = {k % 2 == 0, true, k % 2 == 1, true};
      r.foot_positions.assign(4, Vec3(0.2, 0.1, 0.02));
    }
    ocp.setReferences(refs);
    VecX q0 = model.randomConfiguration(rng);
    ocp.setInitialState(model.randomConfiguration(rng), test::randomVector(rng, model.nv));
    w = ocp.constantTrajectory(q0, test::randomVector(rng, model.nv));
    for (int k = 0; k <= N; ++k) {
      w.q[k] = model.randomConfiguration(rng);
      w.v[k] = test::randomVector(rng, model.nv);
      if (k < N) {
        w.tau[k] = test::randomVector(rng, model.nj, 5.0);
        w.lambda[k] = test::randomVector(rng, 12, 40.0);
        w.a.push_back(test::randomVector(rng, model.nv));
      }
    }
  }
  /// The hind pair on three nodes, the subsystem of the consensus-term tests.
  OcpProblem hindPair() const {
    return OcpProblem(model, feet, model.jointsWithPrefix({"RL_", "RR_"}), {2, 3}, {0.01, 0.02, 0.02});
  }
  RobotModel model;
  std::vector<int> feet;
};

inline OcpEvaluation evaluated(OcpProblem& ocp, const OcpTrajectory& w) {
  OcpEvaluation e;
  ocp.evaluate(w, e);
  return e;
}

/// The hind pair at a seeded random state, and its evaluation before any node term is
/// added: the set-up of the node-term tests (rng goes on from there).
struct HindPairAt {
  explicit HindPairAt(unsigned seed) : problem(s.hindPair()), rng(seed) {
    s.prepare(problem, w, rng);
    plain = evaluated(problem, w);
  }
  Scenario s;
  OcpProblem problem;
  std::mt19937 rng;
  OcpTrajectory w;
  OcpEvaluation plain;
};

/// Finite differences of a node quantity over z_k via the problem's own retraction.
inline MatX nodeFiniteDifferences(OcpProblem& ocp, const OcpTrajectory& w, int node, int at,
                                  const std::function<VecX(const OcpEvaluation&)>& pick) {
  const double h = 1e-5;  // smaller steps lose more to round-off at these random states
  std::vector<VecX> dz(ocp.horizon() + 1);
  for (int k = 0; k <= ocp.horizon(); ++k) dz[k] = VecX::Zero(ocp.nz(k));
  OcpEvaluation ep, em;
  MatX J;
  for (int i = 0; i < ocp.nz(at); ++i) {
    dz[at].setZero();
    dz[at][i] = 1.0;
    OcpTrajectory wp = w, wm = w;
    ocp.retract(wp, dz, h);
    ocp.retract(wm, dz, -h);
    ocp.evaluate(wp, ep);
    const VecX fp = pick(ep);
    ocp.evaluate(wm, em);
    const VecX fm = pick(em);
    if (i == 0) J.resize(fp.size(), ocp.nz(at));
    J.col(i) = (fp - fm) / (2 * h);
  }
  (void)node;
  return J;
}

inline void checkDerivatives(OcpProblem& ocp, OcpTrajectory& w) {
  OcpEvaluation e;
  ocp.evaluate(w, e);
  ASSERT_TRUE(e.ok());
  for (int k : {0, 1, ocp.horizon()}) {
    const NodeEvaluation n = e.nodes[k];
    const MatX g = nodeFiniteDifferences(
        ocp, w, k, k, [&](const OcpEvaluation& x) { return VecX::Constant(1, x.nodes[k].cost); });
    EXPECT_LT(test::relativeError(n.gradient.transpose(), g), 1e-6) << "cost gradient, node " << k;
    if (n.c.size() > 0) {
      const MatX cz =
          nodeFiniteDifferences(ocp, w, k, k, [&](const OcpEvaluation& x) { return x.nodes[k].c; });
      EXPECT_LT(test::relativeError(n.c_z, cz), 1e-6) << "constraint Jacobian, node " << k;
    }
    if (k < ocp.horizon()) {
      const MatX dz =
          nodeFiniteDifferences(ocp, w, k, k, [&](const OcpEvaluation& x) { return x.nodes[k].defect; });
      EXPECT_LT(test::relativeError(n.defect_z, dz), 1e-6) << "defect / z_k, node " << k;
      const MatX dn =
          nodeFiniteDifferences(ocp, w, k, k + 1, [&](const OcpEvaluation& x) { return x.nodes[k].defect; });
      EXPECT_LT(test::relativeError(n.defect_next, dn.leftCols(ocp.nx())), 1e-6)
          << "defect / x_{k+1}, node " << k;
    }
    // The Gauss-Newton Hessian is symmetric positive semi-definite.
    EXPECT_LT((n.hessian - n.hessian.transpose()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatX>(n.hessian).eigenvalues().minCoeff(), -1e-8);
  }
  const MatX d0 =
      nodeFiniteDifferences(ocp, w, 0, 0, [](const OcpEvaluation& x) { return x.initial_defect; });
  EXPECT_LT(test::relativeError(e.initial_defect_z, d0.leftCols(ocp.nx())), 1e-6);
}

}  // namespace dwmpc::ocp_test
