#pragma once
// The sqp backend's settings and how its options set them.

#include <dwmpc/solver/subsystem_solver.hpp>

namespace dwmpc::sqp {

/// How the Schur complement of the equality rows is factorised.
enum class SchurFactorization {
  Cholmod,           // SuiteSparse CHOLMOD, supernodal (the default)
  BlockTridiagonal,  // dense LL^T per node block (no sparse overhead; small blocks)
};

struct SqpSettings {
  double tolerance_violation = 1e-6;
  double tolerance_stationarity = 1e-4;
  double tolerance_complementarity = 1e-6;
  long max_iterations = 100;
  double mu_initial = 1e-1;
  double mu_min = 1e-9;
  double mu_rti = 1e-3;          // barrier parameter of a cold RTI step
  double regularization = 1e-8;  // added to each node's Hessian
  bool line_search = true;
  bool rti_line_search = false;
  long rti_qp_iterations = 1;  // interior-point iterations on the QP of one RTI step
  // Without rti_line_search, an RTI step's linear solve is refined until its residual is
  // below this times the KKT residual of the linearisation point, its stationarity and its
  // constraint rows each against their own (or to round-off).
  double rti_solve_tolerance = 1e-6;
  SchurFactorization schur_factorization = SchurFactorization::Cholmod;
  // Shrink CHOLMOD's OpenMP team to the free cores and run BLAS single-threaded (process-
  // wide settings: see library_threads.hpp); false leaves both as the process has them.
  bool limit_library_threads = true;
  long print_level = 0;  // 0 silent, 1 a line per iteration, 2 + line search, 3 + KKT accuracy
};

/// `settings` with `options` applied; throws SolverError naming an unknown, mistyped or
/// out-of-range option (and leaves nothing half applied).
SqpSettings withOptions(SqpSettings settings, const SolverOptions& options);

}  // namespace dwmpc::sqp
