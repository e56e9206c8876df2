#include <algorithm>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <dwmpc/util/index_range.hpp>
#include <iterator>
#include <numeric>
#include <stdexcept>

#include "node_rows.hpp"

namespace dwmpc {

namespace {

/// A group of constraint rows: how many it adds at node k, and adding them.
struct RowTerm {
  const char* name;
  int (OcpProblem::*count)(int k) const;
  void (OcpProblem::*add)(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e,
                          ConstraintRows& rows) const;
};

void checkRowCount(const char* term, int added, int declared) {
  if (added != declared)
    throw std::logic_error(std::string("OcpProblem: the ") + term + " rows added (" + std::to_string(added) +
                           ") differ in number from the rows declared (" + std::to_string(declared) + ")");
}

}  // namespace

OcpProblem::OcpProblem(const RobotModel& model, std::vector<int> contact_frames, std::vector<int> own_joints,
                       std::vector<int> own_contacts, std::vector<double> dt, OcpWeights weights,
                       OcpLimits limits, bool own_base, std::vector<int> shared_contacts)
    : model_(model),
      contact_frames_(std::move(contact_frames)),
      own_joints_(std::move(own_joints)),
      own_contacts_(std::move(own_contacts)),
      shared_contacts_(std::move(shared_contacts)),
      dt_(std::move(dt)),
      weights_(weights),
      limits_(limits) {
  if (dt_.empty()) throw std::invalid_argument("OcpProblem: the horizon needs at least one interval");
  for (double h : dt_)
    if (!(h > 0.0)) throw std::invalid_argument("OcpProblem: every dt must be positive");
  if (weights_.joint_position_per_joint.size() && weights_.joint_position_per_joint.size() != model.nj)
    throw std::invalid_argument("OcpProblem: joint_position_per_joint needs one weight per joint");
  own_base_ = own_base;
  nbase_ = own_base ? model.nbase_v : 0;
  for (int c : shared_contacts_)
    if (std::find(own_contacts_.begin(), own_contacts_.end(), c) != own_contacts_.end())
      throw std::invalid_argument("OcpProblem: a contact is both own and shared");
  if (!shared_contacts_.empty() && nbase_ == 0)
    throw std::invalid_argument("OcpProblem: shared contact forces act on the base; this subsystem has none");
  force_contacts_ = own_contacts_;
  force_contacts_.insert(force_contacts_.end(), shared_contacts_.begin(), shared_contacts_.end());
  for (int k = 0; k < nbase_; ++k) dofs_.push_back(k);
  own_joint_slot_.assign(model.nj, -1);
  for (std::size_t t = 0; t < own_joints_.size(); ++t) {
    own_joint_slot_.at(own_joints_[t]) = static_cast<int>(t);
    dofs_.push_back(model.nbase_v + own_joints_[t]);
  }
  ndof_ = static_cast<int>(dofs_.size());
  data_ = std::make_unique<OcpData>(*this);
  q0_ = model.neutral();
  v0_ = VecX::Zero(model.nv);
}

OcpProblem OcpProblem::wholeBody(const RobotModel& model, std::vector<int> contact_frames,
                                 std::vector<double> dt, OcpWeights weights, OcpLimits limits) {
  const int nc = static_cast<int>(contact_frames.size());
  return OcpProblem(model, std::move(contact_frames), indexRange(model.nj), indexRange(nc), std::move(dt),
                    weights, limits, true);
}

void OcpProblem::setEndEffector(int frame) {
  if (frame < -1 || frame >= static_cast<int>(model_.frames.size()))
    throw std::invalid_argument("OcpProblem::setEndEffector: no frame " + std::to_string(frame));
  end_effector_ = frame;
  carries_end_effector_ = false;
  if (frame < 0) return;
  // Carried by the owner of the joint that moves the frame's body.
  const int body = model_.frames[frame].body;
  carries_end_effector_ = body == 0 ? nbase_ > 0 : own_joint_slot_[body - 1] >= 0;
}

void OcpProblem::setReferences(const std::vector<NodeReference>& references) {
  if (static_cast<int>(references.size()) != horizon() + 1)
    throw std::invalid_argument("OcpProblem: expected " + std::to_string(horizon() + 1) +
                                " node references, got " + std::to_string(references.size()));
  for (const auto& r : references) {
    if (r.joint_positions.size() != model_.nj || r.stance.size() != contact_frames_.size() ||
        r.foot_positions.size() != contact_frames_.size())
      throw std::invalid_argument("OcpProblem: a node reference has the wrong number of joints or contacts");
  }
  references_ = references;  // into the last ones' storage: no allocation once the sizes settle
}

void OcpProblem::setInitialState(const VecX& q0, const VecX& v0) {
  if (q0.size() != model_.nq || v0.size() != model_.nv)
    throw std::invalid_argument("OcpProblem: initial state has the wrong size");
  q0_ = q0;
  v0_ = v0;
}

void OcpProblem::evaluateNode(OcpData& data, int k, const OcpTrajectory& w, NodeEvaluation& e) const {
  // The rows in this order: each term's rows at the same place at every evaluation.
  static constexpr RowTerm kRowTerms[] = {
      {"contact", &OcpProblem::contactRowCount, &OcpProblem::addContactRows},
      {"shared contact", &OcpProblem::sharedContactRowCount, &OcpProblem::addSharedContactRows},
      {"torque limit", &OcpProblem::torqueLimitRowCount, &OcpProblem::addTorqueLimitRows},
      {"joint position limit", &OcpProblem::jointPositionLimitRowCount,
       &OcpProblem::addJointPositionLimitRows},
      {"joint velocity limit", &OcpProblem::jointVelocityLimitRowCount,
       &OcpProblem::addJointVelocityLimitRows},
  };
  const int N = horizon(), nzk = nz(k);
  e.cost = 0.0;
  e.gradient.setZero(nzk);
  e.hessian.setZero(nzk, nzk);
  e.dynamics_ok = true;
  constexpr int kTerms = static_cast<int>(std::size(kRowTerms));
  // Range loops, not kRowTerms[t]: GCC 12's bounds sanitizer misreads an indexed
  // pointer-to-member call (a false "index out of bounds" under -fsanitize=undefined).
  int term_rows[kTerms], row_count = 0, t = 0;
  for (const RowTerm& term : kRowTerms) row_count += term_rows[t++] = (this->*term.count)(k);
  for (std::size_t i = 0; i < node_terms_.size(); ++i)
    row_count += data.node_term_rows[i] = node_terms_[i]->rowCount(*this, k);
  ConstraintRows rows(e, row_count, nzk);
  if (k < N)
    addDynamics(data, k, w, e);
  else
    forwardKinematics(model_, data.robot, w.q[k], w.v[k]);
  // The costs, then the rows (a stance foot's velocity cost, when it has one, with its
  // rows): the order of the sums is the same at every evaluation.
  addStateCosts(data, k, w, e, k < N ? 1.0 : weights_.terminal_scale);
  for (const auto& term : node_terms_) term->addCosts(*this, k, w, e);
  if (k < N) {
    addControlCosts(k, w, e);
    addForceCosts(k, w, e);
    for (const auto& term : node_terms_) term->addControlCosts(*this, k, w, e);
  }
  t = 0;
  for (const RowTerm& term : kRowTerms) {
    const int before = rows.count();
    (this->*term.add)(data, k, w, e, rows);
    checkRowCount(term.name, rows.count() - before, term_rows[t++]);
  }
  for (std::size_t i = 0; i < node_terms_.size(); ++i) {
    const int before = rows.count();
    node_terms_[i]->addRows(*this, k, w, e, rows);
    const int added = rows.count() - before;
    if (added != data.node_term_rows[i])  // the name only then: it is a string
      checkRowCount(node_terms_[i]->name().c_str(), added, data.node_term_rows[i]);
  }
}

void OcpProblem::setCostShares(CostShares shares) {
  if (!shares.force.empty() && shares.force.size() != contact_frames_.size())
    throw std::invalid_argument("OcpProblem::setCostShares: expected one force share per contact frame");
  shares_ = std::move(shares);
}

void OcpProblem::addNodeTerm(std::shared_ptr<NodeTerm> term) {
  if (!term) throw std::invalid_argument("OcpProblem::addNodeTerm: no term");
  node_terms_.push_back(std::move(term));
}

void OcpProblem::evaluate(const OcpTrajectory& w, OcpEvaluation& out) { evaluate(w, out, *data_); }

void OcpProblem::evaluate(const OcpTrajectory& w, OcpEvaluation& out, OcpData& data) const {
  const int N = horizon(), n = ndof_;
  if (references_.empty()) throw std::logic_error("OcpProblem::evaluate: set the references first");
  if (data.Jq.cols() != ndof_ || data.robot.M.rows() != model_.nv)
    throw std::invalid_argument("OcpProblem::evaluate: the data was made for another problem");
  data.node_term_rows.resize(node_terms_.size());
  out.nodes.resize(N + 1);
  out.cost = 0.0;
  for (int k = 0; k <= N; ++k) {
    evaluateNode(data, k, w, out.nodes[k]);
    out.cost += out.nodes[k].cost;
  }
  VecX& dq = data.dq_node;
  model_.difference(q0_, w.q[0], dq);
  out.initial_defect.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    out.initial_defect[i] = dq[dofs_[i]];
    out.initial_defect[n + i] = w.v[0][dofs_[i]] - v0_[dofs_[i]];
  }
  out.initial_defect_z.setIdentity(2 * n, 2 * n);
  if (nbase_ > 0)
    out.initial_defect_z.block<3, 3>(3, 3) = rightJacobianInverseSO3(out.initial_defect.segment<3>(3));
}

void OcpProblem::retract(OcpTrajectory& w, const std::vector<VecX>& dz, double alpha) const {
  const int N = horizon(), n = ndof_, nt = static_cast<int>(own_joints_.size());
  VecX& dq_full = retract_dq_;
  dq_full.resize(model_.nv);
  for (int k = 0; k <= N; ++k) {
    dq_full.setZero();
    for (int i = 0; i < n; ++i) {
      dq_full[dofs_[i]] = alpha * dz[k][i];
      w.v[k][dofs_[i]] += alpha * dz[k][n + i];
    }
    model_.integrate(w.q[k], dq_full, retract_q_);
    w.q[k] = retract_q_;
    if (k == N) break;
    for (int t = 0; t < nt; ++t) w.tau[k][own_joints_[t]] += alpha * dz[k][2 * n + t];
    for (std::size_t c = 0; c < force_contacts_.size(); ++c)
      w.lambda[k].segment<3>(3 * force_contacts_[c]) += alpha * dz[k].segment<3>(2 * n + nt + 3 * c);
  }
}

void OcpProblem::rollout(OcpTrajectory& w, int from) {
  const int N = horizon(), nt = static_cast<int>(own_joints_.size());
  OcpData& data = *data_;
  VecX& tau_own = data.tau_own;  // the evaluation's scratch: a shift allocates nothing
  tau_own.resize(nt);
  const VecX none;
  for (int k = std::max(0, from); k < N; ++k) {
    for (int t = 0; t < nt; ++t) tau_own[t] = w.tau[k][own_joints_[t]];
    EulerStep& st = *data.step;
    if (!st.compute(data.robot, w.q[k], w.v[k], tau_own, w.lambda[k], w.a.empty() ? none : w.a[k], dt_[k],
                    false))
      return;  // leave the rest as it is: the solver will see the defect
    VecX& dq = data.dq_node;
    model_.difference(w.q[k + 1], st.qNext(), dq);
    VecX& dq_own = retract_dq_;
    dq_own.setZero(model_.nv);
    for (int d : dofs_) {
      dq_own[d] = dq[d];
      w.v[k + 1][d] = st.vNext()[d];
    }
    model_.integrate(w.q[k + 1], dq_own, retract_q_);
    w.q[k + 1] = retract_q_;
  }
}

OcpTrajectory OcpProblem::constantTrajectory(const VecX& q, const VecX& v) const {
  const int N = horizon();
  OcpTrajectory w;
  w.q.assign(N + 1, q);
  w.v.assign(N + 1, v);
  w.tau.assign(N, VecX::Zero(model_.nj));
  w.lambda.assign(N, VecX::Zero(3 * contact_frames_.size()));
  for (int k = 0; k < N; ++k) {
    int stance = 0;
    for (std::size_t c = 0; c < contact_frames_.size(); ++c)
      stance += references_.empty() || references_[k].stance[c];
    for (std::size_t c = 0; c < contact_frames_.size(); ++c)
      if ((references_.empty() || references_[k].stance[c]) && stance > 0)
        w.lambda[k][3 * c + 2] = -model_.gravity.z() * model_.totalMass() / stance;
  }
  return w;
}

OcpData::OcpData(const OcpProblem& p)
    : step(std::make_unique<EulerStep>(p.model(), p.contactFrames(), p.ownJoints(), p.forceContacts(),
                                       p.own_base_)),
      robot(p.model()),
      J(MatX::Zero(6, p.model().nv)),
      Jq(MatX::Zero(3, p.ndof())),
      dvdq(MatX::Zero(3, p.model().nv)) {
  if (p.coupling_rows_) {
    step->setCouplingRows(*p.coupling_rows_);
    coupling.assign(p.horizon(), MatX());
    adjoint.assign(p.horizon(), MatX());
  }
}

}  // namespace dwmpc
