#include "standing_pose.hpp"

#include <algorithm>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/robot_data.hpp>
#include <dwmpc/model/srdf.hpp>
#include <dwmpc/util/strings.hpp>
#include <sstream>

namespace dwmpc::app {

namespace {

double clampToLimits(const Body& b, double x) { return std::clamp(x, b.lower, b.upper); }

struct LegSolution {
  VecX q;
  double error = 1e9, torque = 1e9;
};

/// Damped least squares for the foot frame at target (base frame = world here), joints
/// kept within their limits; the holding torque J^T f for a share of the weight.
LegSolution solveLeg(const RobotModel& model, const Limb& leg, VecX q, const Vec3& target, double share) {
  RobotData data(model);
  MatX J(6, model.nv);
  const int frame = model.frameId(leg.foot);
  for (int it = 0; it < 300; ++it) {
    forwardKinematics(model, data, q);
    const Vec3 e = target - framePlacement(model, data, frame).p;
    if (e.norm() < 1e-7) break;
    frameJacobian(model, data, frame, J);
    MatX Jl(3, leg.joints.size());
    for (std::size_t k = 0; k < leg.joints.size(); ++k)
      Jl.col(k) = J.block<3, 1>(0, model.nbase_v + leg.joints[k]);
    const double lambda = 1e-2;
    const VecX dq =
        Jl.transpose() * (Jl * Jl.transpose() + lambda * lambda * Mat3::Identity()).ldlt().solve(e);
    for (std::size_t k = 0; k < leg.joints.size(); ++k) {
      const int j = leg.joints[k];
      q[model.nbase_q + j] =
          clampToLimits(jointBody(model, j), q[model.nbase_q + j] + std::clamp(dq[k], -0.2, 0.2));
    }
  }
  forwardKinematics(model, data, q);
  LegSolution s;
  s.q = q;
  s.error = (target - framePlacement(model, data, frame).p).norm();
  frameJacobian(model, data, frame, J);
  double t = 0.0;
  for (int j : leg.joints) t += std::pow(J(2, model.nbase_v + j) * share, 2);
  s.torque = std::sqrt(t);
  return s;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

double legReach(const RobotModel& model, const Limb& leg) {
  const Frame& foot = model.frames[model.frameId(leg.foot)];
  double reach = foot.placement.p.norm();
  for (int b = foot.body; b != leg.first_body && b > 0; b = model.bodies[b].parent)
    reach += model.bodies[b].placement.p.norm();
  return reach;
}

VecX clampedNeutral(const RobotModel& model) {
  VecX q = model.neutral();
  for (int j = 0; j < model.nj; ++j) q[model.nbase_q + j] = clampToLimits(jointBody(model, j), 0.0);
  return q;
}

StandingPose srdfPose(const RobotModel& model, const std::string& srdf_path, const std::string& name) {
  const std::vector<SrdfPosture> postures = loadSrdfPostures(srdf_path);
  std::vector<std::string> names;
  for (const auto& p : postures) names.push_back(p.name);
  const SrdfPosture* chosen = nullptr;
  for (const auto& p : postures)
    if (p.name == (name.empty() ? "standing" : name)) chosen = &p;
  if (!chosen && name.empty() && !postures.empty()) chosen = &postures.front();
  if (!chosen)
    throw ModelError(
        srdf_path + ": no <group_state name=\"" + (name.empty() ? "standing" : name) + "\">" +
        (names.empty() ? std::string(" (the file has none)") : "; the file has: " + joinNames(names)));
  StandingPose pose;
  pose.joints = clampedNeutral(model).tail(model.nj);
  pose.from = "SRDF " + srdf_path + ", group_state '" + chosen->name + "'";
  std::vector<bool> set(model.nj, false);
  for (const auto& [joint, value] : chosen->joints) {
    const auto all = model.jointNames();
    if (std::find(all.begin(), all.end(), joint) == all.end())
      throw ModelError(srdf_path + ": group_state '" + chosen->name + "': joint '" + joint +
                       "' is not a moving joint of " + model.source +
                       "; closest: " + closestNames(joint, all, 3));
    const int j = model.jointIndex(joint);
    const Body& b = jointBody(model, j);
    if (value < b.lower - 1e-9 || value > b.upper + 1e-9)
      throw ModelError(srdf_path + ": group_state '" + chosen->name + "': joint '" + joint + "' = " +
                       fmt(value) + " is outside its limits [" + fmt(b.lower) + ", " + fmt(b.upper) + "]");
    pose.joints[j] = value;
    set[j] = true;
  }
  for (int j = 0; j < model.nj; ++j)
    if (!set[j])
      pose.notes.push_back("joint '" + model.jointNames()[j] +
                           "' not in the group_state: " + fmt(pose.joints[j]));
  return pose;
}

StandingPose computedPose(const RobotModel& model, const RobotAnatomy& anatomy) {
  VecX q = clampedNeutral(model);
  RobotData data(model);
  forwardKinematics(model, data, q);
  const auto legs = anatomy.legs();
  const double share = model.totalMass() * 9.81 / static_cast<double>(legs.size());
  StandingPose pose;
  pose.from = "computed: each foot under its hip at 70 % of the leg's reach, least holding torque";
  for (const Limb* leg : legs) {
    const double reach = legReach(model, *leg);
    const Vec3 hip = model.bodies[leg->first_body].placement.p;
    const Vec3 hanging = framePlacement(model, data, model.frameId(leg->foot)).p;
    const Vec3 target(hanging.x(), hanging.y(), hip.z() - 0.7 * reach);
    // Starts with the knee bent either way, the other joints at zero.
    LegSolution best;
    for (double bend : {0.0, 0.6, -0.6, 1.2, -1.2}) {
      VecX start = q;
      for (std::size_t k = 1; k < leg->joints.size(); ++k) {
        const int j = leg->joints[k];
        const double sign = k % 2 == 1 ? 1.0 : -2.0;  // thigh one way, knee twice the other
        start[model.nbase_q + j] = clampToLimits(jointBody(model, j), sign * bend);
      }
      const LegSolution s = solveLeg(model, *leg, start, target, share);
      if (s.error < 1e-3 * reach && (best.error >= 1e-3 * reach || s.torque < best.torque))
        best = s;
      else if (best.error >= 1e-3 * reach && s.error < best.error)
        best = s;
    }
    for (int j : leg->joints) q[model.nbase_q + j] = best.q[model.nbase_q + j];
    if (best.error >= 1e-3 * reach)
      pose.notes.push_back("leg " + leg->name + ": its foot reaches " + fmt(best.error) +
                           " m short of under its hip within the joint limits");
  }
  pose.joints = q.tail(model.nj);
  return pose;
}

}  // namespace dwmpc::app
