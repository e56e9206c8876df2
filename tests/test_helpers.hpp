#pragma once
// Shared test helpers: shipped model paths, random states, finite differences.
#include <dwmpc/model/robot_model.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>

namespace dwmpc::test {

inline std::string robotPath(const std::string& name) {
  return std::string(DWMPC_CONFIG_DIR) + "/robots/" + name + ".urdf";
}

/// Writes text to a fresh file in the temp directory and returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("dwmpc_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

inline VecX randomVector(std::mt19937& rng, int n, double scale = 1.0) {
  std::normal_distribution<double> d(0.0, scale);
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

/// Central differences of f over a vector argument (plain vector space).
inline MatX centralDifferences(const std::function<VecX(const VecX&)>& f, const VecX& x, double h = 1e-6) {
  const VecX f0 = f(x);
  MatX J(f0.size(), x.size());
  for (int i = 0; i < x.size(); ++i) {
    VecX xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    J.col(i) = (f(xp) - f(xm)) / (2 * h);
  }
  return J;
}

inline double relativeError(const MatX& a, const MatX& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

}  // namespace dwmpc::test
