#pragma once
// How the consensus engine iterates; read from a split file's [consensus] table, and
// overridden by a scenario's.

#include <optional>

namespace dwmpc {

struct ConsensusSettings {
  // Defaults tuned on the quadruped trot (dwmpc study convergence, docs/benchmarks.md);
  // relative to the cost weights (base velocity 1e3), not the paper's acados scaling.
  double rho_linear = 300.0;   // consensus weight on the base linear velocity
  double rho_angular = 300.0;  // ... and angular velocity
  // The proximal term is off by default: measured here it barely speeds the convergence
  // study (docs/benchmarks.md) and leaves the closed-loop residual as it is (sigma = 1:
  // 0.0245 in two seeds of the pushed trot, as without it). Before the stance rows at the
  // plan's last node it broke the real-time iteration after receding-horizon shifts (the
  // defects at the linearisation point grew every tick, 0.01 to 3 within 0.1 s).
  double sigma = 0.0;  // proximal weight towards the last iterate (states)
  // Shared contact forces (ConsensusTerms): every subsystem with the base optimises copies
  // of all contact forces, kept in consensus like the base twist.
  bool share_contact_forces = true;
  double rho_force = 0.1;                   // consensus weight per force entry [1/N^2]
  bool share_costs = true;                  // split the base cost and force regularisation among copies
  double tolerance = 1e-3;                  // on ||r||_2 over the horizon
  double force_tolerance = 1.0;             // on ||r_lambda||_2 over the horizon [N]
  double local_violation_tolerance = 1e-4;  // solve() also waits for feasible local iterates
  int max_iterations = 50;
  // ADMM updates per linearisation of the local problems (newton_step). The first takes
  // the Newton step; each further one re-solves the same linearised problem with the new
  // duals and consensus (SubsystemSolver::resolveStep): the sqp backend reuses its
  // factorisation, so an update costs a back-solve instead of a step.
  int inner_iterations = 1;
  // Each subsystem's cost also prices what its motion does to the others' dynamics, with
  // their dynamics multipliers (ConsensusTerms): without it the consensus fixed point is
  // off the centralised optimum by the coupling through parameters. Every local
  // evaluation then sweeps the tree once more per other coordinate that can move its rows,
  // and every backend must provide its multipliers.
  bool exchange_sensitivities = false;
  // Each exchange moves the prices this fraction of the way to the new ones. 1 works for
  // front/back; the three-way split with the arm ships 0.15 (0.2 does not converge).
  double sensitivity_relaxation = 0.1;
  // At a receding-horizon shift the node that enters the plan repeats the last node, and
  // its scaled base-twist dual is the last node's times this (0: the new node starts
  // unpriced, 1: a plain repeat). The repeated price pulls the fresh tail to where the old
  // last node had to go; pushed trot, 10 seeds (docs/benchmarks.md): closed-loop residual
  // median 0.0092 with 1, 0.0082 with 0, 0.0080 with 0.5 (one update per tick: 0.0165,
  // 0.0147, 0.0141; 0.3 and 0.7 as 0.5).
  double shifted_dual_scale = 0.5;
  bool local_solve = false;  // false: one Newton step per iteration (the paper); true: solve
  bool parallel = true;      // local solves on worker threads
  // Worker threads when parallel; 0: one per subsystem, at most one per CPU. With more
  // subsystems than workers a worker runs several solves one after the other (the longest
  // of the last iteration spread first) instead of threads preempting each other mid-solve.
  int threads = 0;
  // Worker i on the process's i-th CPU. Unpinned workers woken together were measured to
  // share one CPU until the scheduler moved one: trot tick wall median 7.0-7.4 ms against
  // 4.6 ms pinned, the slowest solve 4.3 ms either way (docs/benchmarks.md section 11).
  bool pin_threads = true;
};

/// The keys one [consensus] table gives, each over a ConsensusSettings (absent: as it was):
/// a scenario's table read once, applied to its split's settings.
struct ConsensusOverrides {
  std::optional<double> rho_linear, rho_angular, sigma, rho_force, tolerance, force_tolerance,
      local_violation_tolerance, sensitivity_relaxation, shifted_dual_scale;
  std::optional<bool> share_contact_forces, share_costs, local_solve, parallel, pin_threads,
      exchange_sensitivities;
  std::optional<int> max_iterations, inner_iterations, threads;
  void applyTo(ConsensusSettings& settings) const;
};

}  // namespace dwmpc
