#pragma once
// How far two trajectories of the same robot are apart over the horizon: the distributed
// solution against the centralised one, a step against the last good iterate.
#include <dwmpc/model/robot_model.hpp>
#include <dwmpc/ocp/ocp_types.hpp>

namespace dwmpc {

struct TrajectoryDeviation {
  double base_position = 0.0;  // max over the nodes of |p_a - p_b| [m] (0 without a floating base)
  double joints = 0.0;         // max over the nodes and joints of |q_a - q_b| [rad or m]
  int joints_node = -1;        // the node where it occurs
};

TrajectoryDeviation maxDeviation(const RobotModel& model, const OcpTrajectory& a, const OcpTrajectory& b);

}  // namespace dwmpc
