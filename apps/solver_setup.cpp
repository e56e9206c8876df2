#include "solver_setup.hpp"

#include <algorithm>
#include <cmath>
#include <dwmpc/config/toml_reader.hpp>

namespace dwmpc::app {

double quantile(std::vector<double> v, double q) {
  // NaN entries (ticks whose iteration failed record no residual) are left out: sorting
  // them is undefined.
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - i) * (v[i + 1] - v[i]);
}

double median(const std::vector<double>& values) { return values.empty() ? 0.0 : quantile(values, 0.5); }

}  // namespace dwmpc::app
