#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/joint_gains.hpp>
#include <dwmpc/util/strings.hpp>

namespace dwmpc {

VecX reflectedInertia(const MatX& mass_matrix, int nbase_v) {
  const MatX inverse = mass_matrix.ldlt().solve(MatX::Identity(mass_matrix.rows(), mass_matrix.cols()));
  const Eigen::Index nj = mass_matrix.rows() - nbase_v;
  VecX inertia(nj);
  for (Eigen::Index j = 0; j < nj; ++j) inertia[j] = 1.0 / inverse(nbase_v + j, nbase_v + j);
  return inertia;
}

namespace {

std::string number(double x) {
  char s[32];
  std::snprintf(s, sizeof(s), "%.4g", x);
  return s;
}

}  // namespace

JointGains jointGains(const RobotModel& model, const MatX& mass_matrix, const LowLevelSettings& settings) {
  JointGains g;
  g.inertia = reflectedInertia(mass_matrix, model.nbase_v);
  const double w = 2.0 * M_PI * settings.bandwidth_hz;
  g.kp = g.inertia * (w * w);
  g.kd = g.inertia * (2.0 * settings.damping_ratio * w);
  g.kp_set.assign(static_cast<std::size_t>(model.nj), false);
  g.kd_set = g.kp_set;
  applyJointOverrides(model, settings.kp, g.kp, &g.kp_set);
  applyJointOverrides(model, settings.kd, g.kd, &g.kd_set);
  return g;
}

double jointLoopSpectralRadius(const MatX& mass_matrix, int nbase_v, const VecX& kp, const VecX& kd, double h,
                               VecX* unstable_mode) {
  const Eigen::Index nv = mass_matrix.rows(), nj = nv - nbase_v;
  VecX k = VecX::Zero(nv), c = VecX::Zero(nv);
  k.tail(nj) = kp;
  c.tail(nj) = kd;
  const MatX inverse = mass_matrix.ldlt().solve(MatX::Identity(nv, nv));
  const MatX mk = inverse * k.asDiagonal(), mc = inverse * c.asDiagonal();
  const MatX I = MatX::Identity(nv, nv);
  // v+ = v - h M^-1 (K x + C v), x+ = x + h v+ on the deviation (x, v) from the plan.
  MatX step(2 * nv, 2 * nv);
  step.topLeftCorner(nv, nv) = I - h * h * mk;
  step.topRightCorner(nv, nv) = h * (I - h * mc);
  step.bottomLeftCorner(nv, nv) = -h * mk;
  step.bottomRightCorner(nv, nv) = I - h * mc;
  const Eigen::EigenSolver<MatX> eigen(step, unstable_mode != nullptr);
  Eigen::Index worst = 0;
  const double radius = eigen.eigenvalues().cwiseAbs().maxCoeff(&worst);
  if (unstable_mode) *unstable_mode = eigen.eigenvectors().col(worst).head(nv).tail(nj).cwiseAbs();
  return radius;
}

void jointTorques(const JointGains& gains, const VecX& tau_ff, const VecX& q_des, const VecX& v_des,
                  const VecX& q, const VecX& v, VecX& tau) {
  const Eigen::Index nj = tau_ff.size();
  tau = tau_ff + gains.kp.cwiseProduct(q_des - q.tail(nj)) + gains.kd.cwiseProduct(v_des - v.tail(nj));
}

std::string unstableGains(const RobotModel& model, const MatX& mass_matrix, const JointGains& g, double h) {
  const std::vector<std::string> names = model.jointNames();
  for (int j = 0; j < model.nj; ++j) {
    const double I = g.inertia[j], a = h * h * g.kp[j] / I, b = h * g.kd[j] / I;
    if (b < 2.0 && a + 2.0 * b < 4.0) continue;
    // The largest gains of a stable loop with this inertia, for the message.
    const double kd_max = 2.0 * I / h, kp_max = (4.0 - 2.0 * b) * I / (h * h);
    std::string fix =
        b >= 2.0 ? "kd below " + number(kd_max) : "kp below " + number(kp_max) + " with this kd";
    return names[static_cast<std::size_t>(j)] + ": kp " + number(g.kp[j]) + ", kd " + number(g.kd[j]) +
           " are unstable at the physics step " + number(1e3 * h) + " ms (reflected inertia " + number(I) +
           " kg m^2: h kd / I = " + number(b) +
           ", must be < 2; h^2 kp / I + 2 h kd / I = " + number(a + 2.0 * b) + ", must be < 4); take " + fix +
           ", or leave the joint's gains to the " +
           "derived defaults (low_level.bandwidth, low_level.damping_ratio)";
  }
  VecX mode;
  const double radius = jointLoopSpectralRadius(mass_matrix, model.nbase_v, g.kp, g.kd, h, &mode);
  if (radius <= 1.0 + 1e-6) return "";
  Eigen::Index worst = 0;
  mode.maxCoeff(&worst);
  return names[static_cast<std::size_t>(worst)] +
         ": the joint-level loop of the whole robot is unstable at the physics step " + number(1e3 * h) +
         " ms (spectral radius " + number(radius) +
         " of its step map; each joint alone is stable, their coupling is not); the unstable motion is led "
         "by this joint: lower its gains or its neighbours'";
}

}  // namespace dwmpc
