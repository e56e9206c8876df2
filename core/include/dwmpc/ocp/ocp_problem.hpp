#pragma once
// The optimal control problem of one (sub)system over N nodes (design-notes section 1):
// semi-implicit Euler dynamics, quadratic tracking costs, contact, friction, torque and
// joint-limit constraints, fixed initial state. The whole body is the subsystem that owns
// every joint and contact, so the split into subsystems reuses this class unchanged.
//
// Variables at node k < N: z_k = (dq, dv, tau, lambda) of the own coordinates: the
// tangent offsets of the own state (base first, then own joints), the own joints'
// torques and the forces of the own contacts, then of the shared ones (contacts of other
// subsystems whose forces this one optimises as local copies: they act on its base, with
// their friction pyramid, but their kinematics belong to their owner). Node N has (dq, dv)
// only. Everything else (other joints' states and accelerations, other contacts' forces)
// is a parameter read from the trajectory.
//
// evaluate() gives, node by node: cost, gradient and Gauss-Newton Hessian; the dynamics
// defect x_{k+1} (-) f(x_k, u_k) with its Jacobians; path constraints lower <= c <= upper
// with their Jacobian. Solvers exploit this stage structure.

#include <dwmpc/algorithms/euler_step.hpp>
#include <dwmpc/ocp/node_evaluation.hpp>
#include <dwmpc/ocp/node_term.hpp>
#include <dwmpc/ocp/ocp_data.hpp>
#include <dwmpc/ocp/ocp_types.hpp>
#include <dwmpc/solver/stage_nlp.hpp>
#include <memory>
#include <optional>

namespace dwmpc {

/// The shares of the costs that several subsystems of a split carry, so that the local
/// costs add up to the centralised one: the base tracking cost, and per contact frame the
/// force regularisation (empty: 1 each).
struct CostShares {
  double base = 1.0;
  std::vector<double> force;
};

class OcpProblem final : public StageNlp {
 public:
  /// dt has one entry per interval (N entries). own_joints index 0..nj-1, own_contacts
  /// index contact_frames.
  /// own_base = false: the base is a parameter like the other subsystems' joints (its
  /// motion, accelerations included, read from the trajectory), for a subsystem that cannot
  /// push it (an arm without contacts).
  /// shared_contacts: other subsystems' contacts whose forces are variables here too.
  OcpProblem(const RobotModel& model, std::vector<int> contact_frames, std::vector<int> own_joints,
             std::vector<int> own_contacts, std::vector<double> dt, OcpWeights weights = {},
             OcpLimits limits = {}, bool own_base = true, std::vector<int> shared_contacts = {});
  /// The centralised problem: every joint and contact.
  static OcpProblem wholeBody(const RobotModel& model, std::vector<int> contact_frames,
                              std::vector<double> dt, OcpWeights weights = {}, OcpLimits limits = {});

  int horizon() const override { return static_cast<int>(dt_.size()); }
  int nx() const override { return 2 * ndof_; }
  int nu() const { return static_cast<int>(own_joints_.size() + 3 * force_contacts_.size()); }
  int nz(int k) const override { return k < horizon() ? nx() + nu() : nx(); }
  int rotationOffset() const override { return nbase_ > 0 ? 3 : -1; }
  int ndof() const { return ndof_; }
  /// Own base coordinates at the front of dq and dv: 6 (floating base, own) or 0.
  int nbase() const { return nbase_; }
  bool ownsBase() const { return nbase_ > 0; }
  const std::vector<int>& dofs() const { return dofs_; }
  const std::vector<int>& ownJoints() const { return own_joints_; }
  const std::vector<int>& ownContacts() const { return own_contacts_; }
  const std::vector<int>& sharedContacts() const { return shared_contacts_; }
  /// The contacts whose forces are variables: own, then shared.
  const std::vector<int>& forceContacts() const { return force_contacts_; }
  const std::vector<int>& contactFrames() const { return contact_frames_; }
  const std::vector<double>& dt() const { return dt_; }
  const RobotModel& model() const { return model_; }
  const OcpWeights& weights() const { return weights_; }
  const OcpLimits& limits() const { return limits_; }

  /// The frame whose world position tracks the references' end-effector targets (-1: none).
  /// The subsystem that owns the frame's joint carries the cost (in a split, the arm: it
  /// reaches around the base the others move), the centralised problem all of it.
  void setEndEffector(int frame);
  int endEffector() const { return end_effector_; }
  /// N + 1 references (contact schedule included). Throws std::invalid_argument on sizes.
  void setReferences(const std::vector<NodeReference>& references);
  const std::vector<NodeReference>& references() const { return references_; }
  void setInitialState(const VecX& q0, const VecX& v0);
  const VecX& initialConfiguration() const { return q0_; }
  const VecX& initialVelocity() const { return v0_; }
  void setCostShares(CostShares shares);
  const CostShares& costShares() const { return shares_; }
  /// Terms added to every node's evaluation after the problem's own, in this order (e.g. a
  /// split's consensus terms). The problem shares their ownership with the caller, who
  /// may change their data between evaluations.
  void addNodeTerm(std::shared_ptr<NodeTerm> term);
  const std::vector<std::shared_ptr<NodeTerm>>& nodeTerms() const { return node_terms_; }

  /// Evaluates everything at w into the problem's own data. Not thread-safe: threads
  /// evaluate into data of their own (below).
  void evaluate(const OcpTrajectory& w, OcpEvaluation& out) override;
  /// The same into data made for this problem (OcpData(problem)): the problem is only
  /// read, and so are its node terms (theirs must be safe to call from several threads).
  void evaluate(const OcpTrajectory& w, OcpEvaluation& out, OcpData& data) const;
  /// When on, evaluate() also keeps each dynamics defect's Jacobian with respect to the
  /// parameters (the other subsystems' coordinates, parameterDofs()): the exact form of
  /// the prices the consensus engine computes from setCouplingRows' factors (the tests
  /// compare the two). Costs a tree sweep per parameter coordinate.
  void setParameterJacobians(bool on) { parameter_jacobians_ = on; }
  /// The coordinates that are parameters here, ascending in the full velocity vector.
  const std::vector<int>& parameterDofs() const;
  bool parameterJacobians() const { return parameter_jacobians_; }
  /// d defect_k / d(dq_P, v_P, a_P) at the last evaluate() into the problem's own data,
  /// nx x 3 |P| (k < N; empty unless setParameterJacobians(true)).
  const std::vector<MatX>& defectParameterJacobians() const { return data_->defect_p; }

  /// The same prices without a sweep per parameter (EulerStep::setCouplingRows): evaluate()
  /// keeps per node k < N how the own motion moves the rows `rows` (full velocity indices)
  /// of the other subsystems' dynamics, and the defect's adjoint on pricedRows(). With nu
  /// this subsystem's dynamics multipliers at node k,
  ///   defectParameterJacobians()[k]^T nu = B_P^T (defectAdjoints()[k] nu),
  /// where B_P, the rows pricedRows() of [dID/dq_P, dID/dv_P, M_.P], are the parameters'
  /// owners' couplingBlocks() at their own points (the same point at consensus).
  void setCouplingRows(std::vector<int> rows);
  /// Full velocity indices of the own rows some parameter moves.
  std::vector<int> pricedRows() const;
  const std::vector<MatX>& couplingBlocks() const { return data_->coupling; }  // |rows| x 3 ndof
  const std::vector<MatX>& defectAdjoints() const { return data_->adjoint; }   // |priced| x nx
  /// w <- w (+) alpha dz on the own variables (dz: one vector per node, nz(k) each).
  void retract(OcpTrajectory& w, const std::vector<VecX>& dz, double alpha) const override;
  /// Recomputes the own state of nodes from + 1 .. N by the dynamics from node `from` on,
  /// with the trajectory's controls (and parameters): a dynamically consistent tail after a
  /// receding-horizon shift. Not thread-safe (the problem's workspaces).
  void rollout(OcpTrajectory& w, int from);
  /// A trajectory that holds x0 at every node with the weight shared by stance feet.
  OcpTrajectory constantTrajectory(const VecX& q, const VecX& v) const;

 private:
  // A node's evaluation (ocp_problem.cpp) is made of terms, each in a file of its own:
  // the dynamics (ocp_dynamics.cpp), the costs (ocp_costs.cpp), and constraint rows that
  // each declare their count at node k beside the code that adds them: the legged terms
  // (legged_terms.cpp) and the joint limits (joint_limit_terms.cpp); then the node terms
  // others added.
  void evaluateNode(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e) const;
  void addDynamics(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e) const;
  void addStateCosts(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e, double scale) const;
  void addControlCosts(int k, const OcpTrajectory& w, NodeEvaluation& e) const;
  int contactRowCount(int k) const;
  void addContactRows(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e,
                      ConstraintRows& rows) const;
  int sharedContactRowCount(int k) const;
  void addSharedContactRows(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e,
                            ConstraintRows& rows) const;
  int torqueLimitRowCount(int k) const;
  void addTorqueLimitRows(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e,
                          ConstraintRows& rows) const;
  int jointPositionLimitRowCount(int k) const;
  void addJointPositionLimitRows(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e,
                                 ConstraintRows& rows) const;
  int jointVelocityLimitRowCount(int k) const;
  void addJointVelocityLimitRows(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e,
                                 ConstraintRows& rows) const;
  /// A stance foot's rows at node k: its height, and its velocity unless a cost holds it.
  int stanceRowCount() const;
  void addStanceRows(OcpData& data, int k, int c, NodeEvaluation& e, ConstraintRows& rows) const;
  void addFrictionRows(const Vec3& lam, int zf, ConstraintRows& rows) const;
  void addForceCosts(int k, const OcpTrajectory& w, NodeEvaluation& e) const;
  /// cost += 1/2 ||p_frame - target||^2_W at the node being evaluated (its kinematics computed).
  void addFramePositionCost(OcpData& data, int frame, const Vec3& target, const Vec3& W,
                            NodeEvaluation& e) const;

  const RobotModel& model_;
  std::vector<int> contact_frames_, own_joints_, own_contacts_, shared_contacts_, force_contacts_, dofs_;
  std::vector<int> own_joint_slot_;  // joint index -> position in own_joints_ (-1: not own)
  std::vector<double> dt_;
  OcpWeights weights_;
  OcpLimits limits_;
  int ndof_ = 0;
  int nbase_ = 0;
  int end_effector_ = -1;
  bool carries_end_effector_ = false;
  std::vector<NodeReference> references_;
  VecX q0_, v0_;
  CostShares shares_;
  std::vector<std::shared_ptr<NodeTerm>> node_terms_;
  friend struct OcpData;  // made from the problem's configuration
  bool own_base_ = true;
  std::optional<std::vector<int>> coupling_rows_;  // once setCouplingRows is called (none is a choice too)
  bool parameter_jacobians_ = false;
  std::unique_ptr<OcpData> data_;        // evaluate(w, out) and rollout() write here
  mutable VecX retract_dq_, retract_q_;  // retract() is const: its scratch
};

}  // namespace dwmpc
