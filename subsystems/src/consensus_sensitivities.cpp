// The exchanged sensitivities of the consensus engine (ConsensusSettings::
// exchange_sensitivities): each subsystem's motion priced by the multipliers of the other
// subsystems' dynamics, so that the consensus fixed point is the centralised optimum.
#include <algorithm>
#include <dwmpc/subsystems/consensus_engine.hpp>
#include <stdexcept>

namespace dwmpc {

void ConsensusEngine::setUpSensitivityExchange() {
  const int n = static_cast<int>(subsystems_.size());
  const RobotModel& model = subsystems_.front().problem->model();
  multipliers_by_subsystem_.resize(n);
  for (int i = 0; i < n; ++i) {
    const ConsensusSubsystem& s = subsystems_[i];
    if (!s.solver->dynamicsMultipliers(multipliers_by_subsystem_[i]))
      throw std::invalid_argument("consensus.exchange_sensitivities: subsystem '" + s.name +
                                  "' uses backend " + s.solver->name() +
                                  ", which does not provide the dynamics multipliers the exchange "
                                  "needs (use sqp or ipopt there, or set it false)");
  }
  // Each subsystem keeps how its motion moves the rows the others' parameters move there.
  for (int j = 0; j < n; ++j) priced_rows_.push_back(subsystems_[j].problem->pricedRows());
  coupling_slot_.assign(n, std::vector<int>(model.nv, -1));
  for (int i = 0; i < n; ++i) {
    std::vector<int> rows;
    for (int j = 0; j < n; ++j)
      if (j != i)
        for (int r : priced_rows_[j])
          if (coupling_slot_[i][r] < 0) {
            coupling_slot_[i][r] = static_cast<int>(rows.size());
            rows.push_back(r);
          }
    subsystems_[i].problem->setCouplingRows(rows);
  }
}

std::vector<std::vector<VecX>> ConsensusEngine::sensitivities() const {
  std::vector<std::vector<VecX>> out;
  for (const auto& t : terms_) out.push_back(t->terms.sensitivity_gradient);
  return out;
}

void ConsensusEngine::setSensitivities(const std::vector<std::vector<VecX>>& gradients) {
  if (gradients.size() != subsystems_.size())
    throw std::invalid_argument("ConsensusEngine::setSensitivities: expected one set per subsystem");
  for (std::size_t i = 0; i < subsystems_.size(); ++i) {
    const OcpProblem& p = *subsystems_[i].problem;
    const int size = p.nx() + 3 * static_cast<int>(contact_owner_.size());
    if (!gradients[i].empty() &&
        (static_cast<int>(gradients[i].size()) != p.horizon() + 1 || gradients[i].front().size() != size))
      throw std::invalid_argument("ConsensusEngine::setSensitivities: subsystem '" + subsystems_[i].name +
                                  "': expected N + 1 gradients over its state and the contact forces");
    setPrices(i, gradients[i]);
  }
}

void ConsensusEngine::setPrices(std::size_t i, const std::vector<VecX>& gradient) {
  ConsensusTerms& ct = terms_[i]->terms;
  ct.sensitivity_gradient = gradient;  // a copy into the storage it had
  ct.sensitivity_q = local_[i].q;      // the anchor of the linear terms: the current iterate
  ct.sensitivity_v = local_[i].v;
  ct.sensitivity_lambda = local_[i].lambda;
}

void ConsensusEngine::exchangeSensitivities() {
  // Subsystem j's dynamics take the others' coordinates P_j as parameters: in the
  // centralised Lagrangian their owners' stationarity has the term
  // (d defect_j / d x_P)^T nu_j. It factors (OcpProblem::setCouplingRows) into j's
  // adjoint u = A_j nu_j on the rows S_j that parameters move, and the owner's own
  // derivative columns on those rows: s_p = [dID_S/dq_p, dID_S/dv_p, M_Sp]^T u. The owner
  // has them from its own evaluation, so nobody sweeps the tree per parameter. Each
  // parameter's owner gets the price on its own state (a parameter acceleration
  // a_k = (v_k+1 - v_k) / dt_k spreads over two nodes; the base, which several subsystems
  // own, is shared evenly among them).
  const int n = static_cast<int>(subsystems_.size());
  const OcpProblem& p0 = *subsystems_.front().problem;
  const int N = p0.horizon();
  const int nbv = p0.model().nbase_v;
  const int nforce = 3 * static_cast<int>(contact_owner_.size());
  sensitivity_exchange_seconds_ = 0.0;
  // Each subsystem's adjoint times its multipliers, where it is solved; then everywhere.
  adjoint_times_nu_.resize(n);
  for (int j = 0; j < n; ++j) {
    if (!solvesHere(j)) continue;
    const OcpProblem& pj = *subsystems_[j].problem;
    const auto& adjoint = pj.defectAdjoints();
    std::vector<VecX>& u = adjoint_times_nu_[j];
    if (static_cast<int>(adjoint.size()) != N || adjoint[0].size() == 0) {  // not linearised yet
      u.clear();
      continue;
    }
    std::vector<VecX>& multipliers = multipliers_by_subsystem_[j];  // sized at construction
    subsystems_[j].solver->dynamicsMultipliers(multipliers);        // provided: checked at construction
    u.resize(N);
    for (int k = 0; k < N; ++k) u[k].noalias() = adjoint[k] * multipliers[k];
  }
  if (transport_) shareAdjointProducts();
  std::vector<std::vector<VecX>>& g = price_scratch_;  // kept: an iteration allocates nothing once warm
  g.resize(n);
  for (int i = 0; i < n; ++i) {
    g[i].resize(N + 1);
    for (VecX& gk : g[i]) gk.setZero(subsystems_[i].problem->nx() + nforce);
  }
  // The prices of the subsystems solved here, from everybody's adjoint products and their
  // own coupling blocks.
  for (int j = 0; j < n; ++j) {
    const OcpProblem& pj = *subsystems_[j].problem;
    if (adjoint_times_nu_[j].empty()) continue;
    const std::vector<int>& rows = priced_rows_[j];
    for (int k = 0; k < N; ++k) {
      const VecX& u = adjoint_times_nu_[j][k];
      const double dt = p0.dt()[k];
      // Column col of subsystem i's coupling block on j's priced rows, times u.
      auto price = [&](int i, const MatX& b, int col) {
        double s = 0.0;
        for (std::size_t r = 0; r < rows.size(); ++r) s += b(coupling_slot_[i][rows[r]], col) * u[r];
        return s;
      };
      for (int d : pj.parameterDofs()) {
        auto give = [&](int i, double share) {
          if (!solvesHere(i)) return;
          const MatX& b = subsystems_[i].problem->couplingBlocks()[k];
          if (b.size() == 0) return;  // the owner has not been linearised
          const int slot = dof_slot_[i][d], ni = subsystems_[i].problem->ndof();
          const double sq = price(i, b, slot), sv = price(i, b, ni + slot), sa = price(i, b, 2 * ni + slot);
          g[i][k][slot] += share * sq;
          g[i][k][ni + slot] += share * (sv - sa / dt);
          g[i][k + 1][ni + slot] += share * sa / dt;
        };
        if (d < nbv) {
          for (int i : base_owners_) give(i, 1.0 / base_owners_.size());
        } else {
          give(joint_owner_[d - nbv], 1.0);
        }
      }
      // The forces of the contacts j does not optimise push its rows too (Jc^T lambda):
      // their price goes to the subsystems that do, shared among the copies.
      for (std::size_t c = 0; c < contact_copies_.size(); ++c) {
        if (hasCopy(c, j)) continue;
        for (int i : contact_copies_[c]) {
          if (!solvesHere(i)) continue;
          const MatX& b = subsystems_[i].problem->couplingBlocks()[k];
          if (b.size() == 0) continue;
          const auto& fc = subsystems_[i].problem->forceContacts();
          const int cc = static_cast<int>(std::find(fc.begin(), fc.end(), static_cast<int>(c)) - fc.begin());
          const int col = 3 * subsystems_[i].problem->ndof() + 3 * cc, nxi = subsystems_[i].problem->nx();
          const double share = 1.0 / contact_copies_[c].size();
          for (int a = 0; a < 3; ++a)
            g[i][k][nxi + 3 * static_cast<int>(c) + a] += share * price(i, b, col + a);
        }
      }
    }
  }
  relaxPrices(g);
  if (transport_) sharePrices();
}

void ConsensusEngine::shareAdjointProducts() {
  sensitivity_exchange_seconds_ += exchangeWithOwners(
      [this](int j, PackedMessage& m) {
        m.put(static_cast<double>(adjoint_times_nu_[j].size()));
        for (const VecX& u : adjoint_times_nu_[j]) {
          m.put(static_cast<double>(u.size()));
          m.put(u);
        }
      },
      [this](int j, PackedMessage& m) {
        std::vector<VecX>& u = adjoint_times_nu_[j];
        u.resize(static_cast<std::size_t>(m.takeDouble()));
        for (VecX& uk : u) {
          uk.resize(static_cast<Eigen::Index>(m.takeDouble()));
          m.take(uk);
        }
      });
}

void ConsensusEngine::sharePrices() {
  sensitivity_exchange_seconds_ += exchangeWithOwners(
      [this](int i, PackedMessage& m) {
        for (const VecX& gk : terms_[i]->terms.sensitivity_gradient) m.put(gk);
      },
      [this](int i, PackedMessage& m) {
        std::vector<VecX>& g = price_scratch_[i];
        for (VecX& gk : g) m.take(gk);
        setPrices(i, g);
      });
}

void ConsensusEngine::relaxPrices(std::vector<std::vector<VecX>>& g) {
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!solvesHere(static_cast<int>(i))) continue;  // its owner relaxes them (sharePrices)
    // Relaxed: the Jacobi iteration on first-order prices overshoots where the coupling is
    // strong (the arm's reaction on the base: undamped, the three-way split does not
    // converge). The fixed point is the same.
    const double theta = settings_.sensitivity_relaxation;
    const std::vector<VecX>& old = terms_[i]->terms.sensitivity_gradient;
    if (old.size() == g[i].size())
      for (std::size_t k = 0; k < g[i].size(); ++k) g[i][k] = theta * g[i][k] + (1.0 - theta) * old[k];
    setPrices(i, g[i]);
  }
}

}  // namespace dwmpc
