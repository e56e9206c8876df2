#include <dwmpc/model/robot_data.hpp>

namespace dwmpc {

RobotData::RobotData(const RobotModel& model)
    : oMb(model.bodies.size()),
      S(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.nv)),
      oI(model.bodies.size(), Mat6::Zero()),
      ov(model.bodies.size(), Vec6::Zero()),
      oa(model.bodies.size(), Vec6::Zero()),
      h(model.bodies.size(), Vec6::Zero()),
      Ia(model.bodies.size(), Vec6::Zero()),
      f(model.bodies.size(), Vec6::Zero()),
      F(model.bodies.size(), Vec6::Zero()),
      fext(model.bodies.size(), Vec6::Zero()),
      Ic(model.bodies.size(), Mat6::Zero()),
      tau(VecX::Zero(model.nv)),
      ddq(VecX::Zero(model.nv)),
      M(MatX::Zero(model.nv, model.nv)),
      M_llt(model.nv),
      dF(model.bodies.size(), Vec6::Zero()),
      dtau_dq(MatX::Zero(model.nv, model.nv)),
      dtau_dv(MatX::Zero(model.nv, model.nv)) {
  contact_points.reserve(64);
}

}  // namespace dwmpc
