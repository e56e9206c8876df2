#pragma once
// A flat foot as a rectangle of four point contacts: the sole's corners, each with its own
// friction pyramid in the OCP, hold the foot's position and orientation in stance and let
// the centre of pressure move over the sole. The corners are frames added to the model on
// the foot frame's body, named "<foot>:front_left", "<foot>:front_right", "<foot>:back_left",
// "<foot>:back_right" (front along the foot frame's x axis, left along its y axis).

#include <array>
#include <dwmpc/model/robot_model.hpp>
#include <string>
#include <vector>

namespace dwmpc {

struct FootSole {
  Vec3 centre = Vec3::Zero();  // the sole's centre in the foot frame (on the ground plane in stance)
  double length = 0.0;         // [m] along the foot frame's x axis
  double width = 0.0;          // [m] along its y axis
};

inline constexpr std::array<const char*, 4> kSoleCornerNames = {"front_left", "front_right", "back_left",
                                                                "back_right"};

/// The four corner frames' names of the foot's sole.
std::vector<std::string> soleCornerNames(const std::string& foot);

/// The corners' positions in the foot frame, in kSoleCornerNames' order.
std::array<Vec3, 4> soleCorners(const FootSole& sole);

/// Adds the four corner frames of foot's sole to the model (placed relative to the foot
/// frame, on its body) and returns their names. Throws ModelError when the foot is no frame,
/// the sole is not a rectangle of positive size, or a corner's name is taken.
std::vector<std::string> addSoleCorners(RobotModel& model, const std::string& foot, const FootSole& sole);

}  // namespace dwmpc
