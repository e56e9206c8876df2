#pragma once
// Loading a RobotModel from URDF (urdfdom). Meshes, materials and package:// URIs are
// ignored (they do not affect dynamics). Fixed joints are merged into the parent body
// with their inertias combined; every URDF link stays available as a frame.

#include <dwmpc/model/robot_model.hpp>
#include <map>
#include <string>
#include <vector>

namespace dwmpc {

enum class BaseChoice { Auto, Floating, Fixed };

struct UrdfOptions {
  /// Link to use as the root. Empty: the URDF's own root. Links that are not connected
  /// to the root (stray roots, or ancestors of a chosen root) are dropped with a warning.
  std::string root_link;
  /// Auto: fixed when the root link is named "world", floating otherwise.
  BaseChoice base = BaseChoice::Auto;
  /// Moving joints to keep. Empty: all. The others are locked (treated as fixed) at
  /// locked_positions[name], default 0.
  std::vector<std::string> keep_joints;
  std::map<std::string, double> locked_positions;
  /// Raise principal moments that violate A + B >= C to A + B (as MuJoCo's
  /// balanceinertia does), with a warning, instead of only warning about them: on by
  /// default so that every command (info, check, mjcf, the closed loop) has the model
  /// MuJoCo accepts.
  bool balance_inertia = true;
};

/// Loads and validates a URDF file. Throws ModelError naming the file and the element.
RobotModel loadUrdf(const std::string& path, const UrdfOptions& options = {});
/// The same from a string; `source` names it in messages.
RobotModel loadUrdfString(const std::string& xml, const std::string& source, const UrdfOptions& options = {});

/// Warnings of the last load on this thread (also logged through spdlog).
const std::vector<std::string>& lastUrdfWarnings();

}  // namespace dwmpc
