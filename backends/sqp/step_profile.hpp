#pragma once
// Where a step's time and operations go, per phase: the figures of the roofline in
// docs/benchmarks.md (bench_ocp). The seconds are measured; the flops are counted from
// the sizes of the dense kernels each phase ran (a multiply-add counts two), not from
// hardware counters.

#include <chrono>

namespace dwmpc::sqp {

/// [s] since t0 on the steady clock: the phases' and the iterations' timer.
inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Of the last step: seconds per phase and how many passes over the nodes its solve took.
struct StepProfile {
  double evaluate_seconds = 0.0;   // the OCP and its derivatives, rows partitioned, A assembled
  double condense_seconds = 0.0;   // barrier terms into the nodes, node factors, V and Ux
  double factorize_seconds = 0.0;  // Schur complement formed and factorised
  double solve_seconds = 0.0;      // back-solves and refinement
  int condensations = 0;           // passes of condense (a re-solve of a kept step takes none)
  int factorizations = 0;          // of the Schur complement
  int backsolves = 0;              // through the node factors and the Schur factor
  int residual_passes = 0;         // condensed KKT residuals at a step (refinement)
  int start_residual_passes = 0;   // ... at the linearisation point (the forcing tolerance)

  StepProfile& operator+=(const StepProfile& o) {  // totals over several steps
    evaluate_seconds += o.evaluate_seconds;
    condense_seconds += o.condense_seconds;
    factorize_seconds += o.factorize_seconds;
    solve_seconds += o.solve_seconds;
    condensations += o.condensations;
    factorizations += o.factorizations;
    backsolves += o.backsolves;
    residual_passes += o.residual_passes;
    start_residual_passes += o.start_residual_passes;
    return *this;
  }
};

/// Floating-point operations of the last step's linear algebra, per phase of StepProfile;
/// the Schur factorisation counted as the block Cholesky's kernels (CHOLMOD's supernodes
/// do the same arithmetic on this structure).
struct StepFlops {
  double condense = 0.0, factorize = 0.0, solve = 0.0;
  double total() const { return condense + factorize + solve; }
  StepFlops& operator+=(const StepFlops& o) {
    condense += o.condense;
    factorize += o.factorize;
    solve += o.solve;
    return *this;
  }
};

}  // namespace dwmpc::sqp
