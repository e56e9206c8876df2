#pragma once
// Values per joint in a configuration file: one number for every joint, or a table by
// joint name or prefix, the longest matching prefix winning (low-level gains, torque and
// velocity limits).
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/model/robot_model.hpp>
#include <string>
#include <vector>

namespace dwmpc {

/// A value for the joints whose name starts with `prefix` (a full name is its own prefix;
/// "" is every joint).
struct JointOverride {
  std::string prefix;
  double value = 0.0;
  std::string where;  // "file: table.key.prefix", for messages
};

/// table.key as overrides, each value in [min, max]; none when the key is absent.
std::vector<JointOverride> readJointOverrides(const TomlTable& table, const std::string& key, double min,
                                              double max);

/// values[j] = the override of joint j's longest matching prefix; `set[j]` marks the
/// joints it gave a value (may be null). Throws ConfigError naming the key of an override
/// that matches no joint, with the closest joint names.
void applyJointOverrides(const RobotModel& model, const std::vector<JointOverride>& overrides, VecX& values,
                         std::vector<bool>* set = nullptr);

}  // namespace dwmpc
