#include "init_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/algorithms/rnea.hpp>
#include <dwmpc/model/robot_data.hpp>

namespace dwmpc::app {

namespace {

/// Three times the torque that holds the standing pose, each leg carrying an equal share.
std::map<int, double> guessTorques(const RobotModel& model, const RobotAnatomy& anatomy, const VecX& q) {
  std::map<int, double> guesses;
  RobotData data(model);
  const VecX zero = VecX::Zero(model.nv);
  VecX tau = bias(model, data, q, zero).tail(model.nj);
  forwardKinematics(model, data, q);
  MatX J(6, model.nv);
  const double share = model.totalMass() * 9.81 / static_cast<double>(anatomy.legs().size());
  for (const Limb* leg : anatomy.legs()) {
    frameJacobian(model, data, model.frameId(leg->foot), J);
    tau -= share * J.row(2).tail(model.nj).transpose();
  }
  for (int j = 0; j < model.nj; ++j) {
    if (placeholderEffort(jointBody(model, j).effort))
      guesses[j] = std::max(1.0, std::ceil(3.0 * std::abs(tau[j])));
  }
  return guesses;
}

}  // namespace

std::string millimetres(double metres) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f mm", 1e3 * metres);
  return s;
}

bool placeholderEffort(double effort) { return !(effort > 0.0) || effort >= 1e4; }

InitPlanResult planRobotInit(const InitRequest& request) {
  InitPlanResult result;
  result.model = std::make_unique<RobotModel>(loadUrdf(request.urdf));
  const RobotModel& model = *result.model;
  const auto shapes = collisionShapes(request.urdf, {}, request.package_paths);
  // The feet are found at zero joints (legs hanging) with a first guess of a foot sphere,
  // then measured again in the standing pose.
  constexpr double kFirstGuessRadius = 0.02;
  const RobotAnatomy hanging =
      findAnatomy(model, clampedNeutral(model), shapes, request.feet, kFirstGuessRadius);
  const StandingPose pose =
      request.srdf.empty() ? computedPose(model, hanging) : srdfPose(model, request.srdf, request.pose);
  VecX q = clampedNeutral(model);
  q.tail(model.nj) = pose.joints;
  std::vector<std::string> feet;
  for (const Limb* l : hanging.legs()) feet.push_back(l->foot);
  RobotAnatomy anatomy = findAnatomy(model, q, shapes, feet, kFirstGuessRadius);
  std::vector<std::string>& guessed = result.guessed;
  for (Limb& l : anatomy.limbs)
    if (l.leg && l.sphere.guessed) {
      l.sphere.radius = std::clamp(0.05 * legReach(model, l), 0.005, 0.05);
      guessed.push_back("foot " + l.foot + ": " + l.sphere.from + " (" + millimetres(l.sphere.radius) +
                        ", 5 % of the leg)");
    }

  RobotInitPlan& plan = result.plan;
  plan.model = &model;
  plan.urdf_source = request.urdf;
  plan.pose = pose;
  RobotData data(model);
  forwardKinematics(model, data, q);
  double lo = 1e9, hi = -1e9;
  for (Limb& l : anatomy.limbs)
    if (l.leg && findSole(model, q, shapes, l))
      guessed.erase(
          std::remove_if(guessed.begin(), guessed.end(),
                         [&](const std::string& g) { return g.rfind("foot " + l.foot + ":", 0) == 0; }),
          guessed.end());  // a sole, not the guessed sphere
  for (const Limb* l : anatomy.legs()) {
    const Transform T = framePlacement(model, data, model.frameId(l->foot));
    // A sole's corners are the contact frames: on the floor when standing.
    const double above = l->flat ? 0.0 : T.p.z() - (T.act(l->sphere.centre).z() - l->sphere.radius);
    const double depth = l->flat ? -T.act(l->sole.centre).z() : footDepth(model, q, l->foot, l->sphere);
    lo = std::min(lo, above);
    hi = std::max(hi, above);
    plan.standing_height = std::max(plan.standing_height, depth);
  }
  plan.ground_height = 0.5 * (lo + hi);
  if (hi - lo > 2e-3)
    guessed.push_back("the feet stand at different heights over their spheres (" + millimetres(lo) + " to " +
                      millimetres(hi) + "): ground_height is their mean");
  plan.anatomy = anatomy;
  plan.guessed_torque = guessTorques(model, anatomy, q);
  for (const auto& [j, t] : plan.guessed_torque)
    guessed.push_back("torque limit of " + model.jointNames()[j] + ": " +
                      std::to_string(static_cast<int>(t)) + " Nm (the URDF has no usable effort)");
  if (request.srdf.empty()) guessed.push_back("standing pose: " + pose.from + " (no --srdf)");
  for (const auto& n : pose.notes) guessed.push_back(n);
  return result;
}

}  // namespace dwmpc::app
