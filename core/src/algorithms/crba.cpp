#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/algorithms/kinematics.hpp>

namespace dwmpc {

namespace detail {

void crbaPass(const RobotModel& model, RobotData& data) {
  const int nb = static_cast<int>(model.bodies.size());
  for (int i = 0; i < nb; ++i) data.Ic[i] = data.oI[i];
  for (int i = nb - 1; i >= 1; --i) data.Ic[model.bodies[i].parent] += data.Ic[i];
  const int nbv = model.nbase_v;
  for (int i = nb - 1; i >= 1; --i) {
    const int k = model.bodies[i].idx_v;
    const Vec6 Fk = data.Ic[i] * data.S.col(k);
    data.M(k, k) = data.S.col(k).dot(Fk);
    for (int a = model.bodies[i].parent; a >= 1; a = model.bodies[a].parent) {
      const int j = model.bodies[a].idx_v;
      data.M(j, k) = data.M(k, j) = data.S.col(j).dot(Fk);
    }
    for (int j = 0; j < nbv; ++j) data.M(j, k) = data.M(k, j) = data.S.col(j).dot(Fk);
  }
  if (nbv > 0) {
    const Eigen::Matrix<double, 6, 6> SB = data.S.leftCols<6>();
    data.M.topLeftCorner<6, 6>() = SB.transpose() * data.Ic[0] * SB;
  }
}

}  // namespace detail

const MatX& crba(const RobotModel& model, RobotData& data, const VecX& q) {
  forwardKinematics(model, data, q);
  detail::crbaPass(model, data);
  return data.M;
}

}  // namespace dwmpc
