#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/mujoco/ground_height_check.hpp>

namespace dwmpc {

void checkGroundHeight(const Simulator& sim, const ProblemConfig& config, const std::string& mjcf) {
  constexpr double kTolerance = 2e-3;  // [m] a millimetre or two of penetration is contact
  double lowest = INFINITY;
  for (double c : sim.footClearance())
    if (std::isfinite(c)) lowest = std::min(lowest, c);
  if (!std::isfinite(lowest) || std::abs(lowest) <= kTolerance) return;
  char text[400];
  std::snprintf(
      text, sizeof(text),
      ": robot.ground_height: %.4f m puts the lowest foot sphere of %s %.1f mm %s its floor at the "
      "standing pose; the ground height is where the contact frames are when the feet touch: try %.4f",
      config.ground_height, mjcf.c_str(), 1e3 * std::abs(lowest), lowest > 0 ? "above" : "into",
      config.ground_height - lowest);
  throw ConfigError(config.file + text);
}

}  // namespace dwmpc
