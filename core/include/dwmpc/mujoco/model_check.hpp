#pragma once
// `dwmpc model check`: our dynamics against MuJoCo's on the same robot, and our step
// derivatives against central finite differences. How a user validates their own URDF.

#include <dwmpc/model/urdf_loader.hpp>
#include <string>
#include <vector>

namespace dwmpc {

struct ModelCheckOptions {
  int samples = 100;
  unsigned seed = 1;
  std::vector<std::string> contact_frames;  // empty: the leaf links on the chains' tip bodies
  double dt = 0.01;
  double dynamics_bound = 1e-9;    // M, b, J, FK against MuJoCo (relative)
  double derivative_bound = 1e-5;  // step derivatives against finite differences (relative)
  int derivative_samples = -1;     // -1: same as samples
};

/// Worst relative error over the samples: max |ours - reference| / max |reference|.
struct ModelCheckResult {
  int samples = 0;
  int nq = 0, nv = 0;
  std::vector<std::string> contact_frames;
  double mass_matrix = 0.0, bias = 0.0, jacobian = 0.0, kinematics = 0.0;
  double step_dx = 0.0, step_du = 0.0;
  double dynamics_bound = 0.0, derivative_bound = 0.0;
  bool passed() const;
};

ModelCheckResult checkModel(const std::string& urdf_path, const UrdfOptions& urdf,
                            const ModelCheckOptions& options);

class EulerStep;
struct RobotData;
/// The oracle of the step derivatives: d(q+, v+)/d(dq, v) and d(q+, v+)/d(tau, lambda) of
/// the semi-implicit Euler step in the tangent space, by central differences at two step
/// sizes with Richardson extrapolation.
void stepDerivativesByDifferences(const RobotModel& model, RobotData& data, EulerStep& step, const VecX& q,
                                  const VecX& v, const VecX& tau, const VecX& lambda, double dt, MatX& Fx,
                                  MatX& Fu);

}  // namespace dwmpc
