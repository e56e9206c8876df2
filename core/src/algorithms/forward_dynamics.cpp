#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/algorithms/forward_dynamics.hpp>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>

namespace dwmpc {

const VecX& forwardDynamics(const RobotModel& model, RobotData& data, const VecX& q, const VecX& v,
                            const VecX& tau, const std::vector<int>& contact_frames, const VecX& lambda) {
  forwardKinematics(model, data, q, v);
  detail::crbaPass(model, data);
  data.ddq.setZero();
  detail::rneaPass(model, data, v, data.ddq, contact_frames, lambda);  // tau = b - Jc^T lambda
  data.ddq = -data.tau;
  data.ddq.tail(model.nj) += tau;
  data.M_llt.compute(data.M);
  data.M_llt.solveInPlace(data.ddq);
  return data.ddq;
}

}  // namespace dwmpc
