#include "sqp_settings.hpp"

#include <dwmpc/solver/option_reader.hpp>

namespace dwmpc::sqp {

SqpSettings withOptions(SqpSettings s, const SolverOptions& options) {
  for (const auto& [key, value] : options) {
    const OptionReader v("sqp", key, value);
    if (key == "tolerance_violation")
      s.tolerance_violation = v.positiveNumber();
    else if (key == "tolerance_stationarity")
      s.tolerance_stationarity = v.positiveNumber();
    else if (key == "tolerance_complementarity")
      s.tolerance_complementarity = v.positiveNumber();
    else if (key == "max_iterations")
      s.max_iterations = v.integerAtLeast(1);
    else if (key == "mu_initial")
      s.mu_initial = v.positiveNumber();
    else if (key == "mu_min")
      s.mu_min = v.positiveNumber();
    else if (key == "mu_rti")
      s.mu_rti = v.positiveNumber();
    else if (key == "regularization")
      s.regularization = v.positiveNumber();
    else if (key == "line_search")
      s.line_search = v.flag();
    else if (key == "rti_line_search")
      s.rti_line_search = v.flag();
    else if (key == "rti_solve_tolerance")
      s.rti_solve_tolerance = v.positiveNumber();
    else if (key == "rti_qp_iterations")
      s.rti_qp_iterations = v.integerAtLeast(1);
    else if (key == "schur_factorization")
      s.schur_factorization = v.choice({"cholmod", "block_tridiagonal"}) == "cholmod"
                                  ? SchurFactorization::Cholmod
                                  : SchurFactorization::BlockTridiagonal;
    else if (key == "limit_library_threads")
      s.limit_library_threads = v.flag();
    else if (key == "print_level")
      s.print_level = v.integer();
    else
      throw SolverError("sqp: unknown option '" + key +
                        "' (known: tolerance_violation, tolerance_stationarity, tolerance_complementarity, "
                        "max_iterations, mu_initial, mu_min, mu_rti, regularization, line_search, "
                        "rti_line_search, rti_qp_iterations, rti_solve_tolerance, schur_factorization, "
                        "limit_library_threads, print_level)");
  }
  return s;
}

}  // namespace dwmpc::sqp
