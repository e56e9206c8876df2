#pragma once
// Shared test helpers: shipped model paths, random states, finite differences.
#include <gtest/gtest.h>

#include <dwmpc/model/robot_model.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <dwmpc/ocp/gait.hpp>
#include <dwmpc/ocp/ocp_problem.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <string>

namespace dwmpc::test {

inline std::string robotPath(const std::string& name) {
  return std::string(DWMPC_CONFIG_DIR) + "/robots/" + name + ".urdf";
}

/// Runs f, expects it to throw an E, and returns the message (a test failure when it
/// throws nothing).
template <typename E, typename F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing was thrown";
  return "";
}

/// A gradient change per node for SubsystemSolver::resolveStep: zero, or `scale` on the
/// first variable of every node from node 1 on.
inline std::vector<VecX> gradientChange(const StageNlp& problem, double scale = 0.0) {
  std::vector<VecX> change;
  for (int k = 0; k <= problem.horizon(); ++k) {
    change.push_back(VecX::Zero(problem.nz(k)));
    if (k > 0) change.back()[0] = scale;
  }
  return change;
}

/// Writes text to a fresh file in the temp directory and returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("dwmpc_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}

/// The shipped quadruped's (and manipulator's) crouch: base 0.32 m up, every leg's thigh
/// 0.8 and calf -1.8 rad, the other joints zero.
inline VecX crouchedPose(const RobotModel& model) {
  VecX q = model.neutral();
  q[2] = 0.32;
  for (int leg = 0; leg < 4; ++leg) {
    q[7 + 3 * leg + 1] = 0.8;
    q[7 + 3 * leg + 2] = -1.8;
  }
  return q;
}

/// The shipped quadruped standing still: N = 8, all feet in stance.
struct Stand {
  Stand() : model(loadUrdf(test::robotPath("quadruped"))) {
    for (const char* f : {"FL_foot", "FR_foot", "RL_foot", "RR_foot"}) feet.push_back(model.frameId(f));
    VecX joints(12);
    joints << 0.2, 0.8, -1.8, -0.2, 0.8, -1.8, 0.2, 0.8, -1.8, -0.2, 0.8, -1.8;
    q = standingConfiguration(model, feet, joints, 0.0265);
    ocp = std::make_unique<OcpProblem>(OcpProblem::wholeBody(model, feet, std::vector<double>(8, 0.01)));
    GaitSettings stand;
    stand.duty_factor = 1.0;
    MotionCommand cmd;
    cmd.base_height = q[2];
    ocp->setReferences(gaitReferences(stand, cmd, referenceStartAt(model, feet, q), joints, ocp->dt()));
    ocp->setInitialState(q, VecX::Zero(model.nv));
  }
  RobotModel model;
  std::vector<int> feet;
  VecX q;
  std::unique_ptr<OcpProblem> ocp;
};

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
