#include <cmath>
#include <dwmpc/model/foot_sole.hpp>
#include <dwmpc/model/model_error.hpp>

namespace dwmpc {

std::vector<std::string> soleCornerNames(const std::string& foot) {
  std::vector<std::string> names;
  for (const char* corner : kSoleCornerNames) names.push_back(foot + ":" + corner);
  return names;
}

std::array<Vec3, 4> soleCorners(const FootSole& sole) {
  const double x = 0.5 * sole.length, y = 0.5 * sole.width;
  return {sole.centre + Vec3(x, y, 0.0), sole.centre + Vec3(x, -y, 0.0), sole.centre + Vec3(-x, y, 0.0),
          sole.centre + Vec3(-x, -y, 0.0)};
}

std::vector<std::string> addSoleCorners(RobotModel& model, const std::string& foot, const FootSole& sole) {
  if (!(std::isfinite(sole.length) && std::isfinite(sole.width) && sole.length > 0.0 && sole.width > 0.0))
    throw ModelError(model.source + ": the sole of '" + foot + "': expected a length and a width > 0, got " +
                     std::to_string(sole.length) + " x " + std::to_string(sole.width) + " m");
  if (!sole.centre.allFinite())
    throw ModelError(model.source + ": the sole of '" + foot + "': its centre is not finite");
  const Frame base = model.frames[static_cast<std::size_t>(model.frameId(foot))];
  const std::vector<std::string> names = soleCornerNames(foot);
  const std::array<Vec3, 4> corners = soleCorners(sole);
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (model.hasFrame(names[k]))
      throw ModelError(model.source + ": the sole of '" + foot + "': a frame '" + names[k] +
                       "' exists already");
    Frame corner;
    corner.name = names[k];
    corner.body = base.body;
    corner.placement = base.placement * Transform{Mat3::Identity(), corners[k]};
    corner.leaf = base.leaf;
    model.frames.push_back(corner);
  }
  return names;
}

}  // namespace dwmpc
