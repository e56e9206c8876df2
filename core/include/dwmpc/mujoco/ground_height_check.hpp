#pragma once
// The problem's ground height against the simulated floor.
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/mujoco/simulator.hpp>
#include <string>

namespace dwmpc {

/// The problem's ground height must put the MJCF's lowest foot on its floor at the standing
/// pose (the simulator's current state): a wrong one (e.g. left at 0 with feet of 2.65 cm
/// radius) has the MPC plan every contact a radius off, and the robot trots on. Throws
/// ConfigError naming the problem file, robot.ground_height and the value that fits.
void checkGroundHeight(const Simulator& sim, const ProblemConfig& config, const std::string& mjcf);

}  // namespace dwmpc
