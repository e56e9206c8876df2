#include <dwmpc/ocp/trajectory_deviation.hpp>

namespace dwmpc {

TrajectoryDeviation maxDeviation(const RobotModel& m, const OcpTrajectory& a, const OcpTrajectory& b) {
  TrajectoryDeviation d;
  for (std::size_t k = 0; k < a.q.size(); ++k) {
    if (m.nbase_v == 6)
      d.base_position = std::max(d.base_position, (a.q[k].head<3>() - b.q[k].head<3>()).norm());
    if (m.nj == 0) continue;
    const double joints = (a.q[k].tail(m.nj) - b.q[k].tail(m.nj)).cwiseAbs().maxCoeff();
    if (joints > d.joints) {
      d.joints = joints;
      d.joints_node = static_cast<int>(k);
    }
  }
  return d;
}

}  // namespace dwmpc
