#include "robot_anatomy.hpp"

#include <algorithm>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/robot_data.hpp>
#include <dwmpc/util/strings.hpp>
#include <numeric>

namespace dwmpc::app {

namespace {

std::string commonPrefix(const std::vector<std::string>& names) {
  if (names.empty()) return "";
  std::string p = names.front();
  for (const auto& n : names)
    p.resize(std::mismatch(p.begin(), p.end(), n.begin(), n.end()).first - p.begin());
  return p;
}

std::string limbName(const RobotModel& model, const Limb& limb) {
  std::vector<std::string> names;
  for (int c = limb.first_body; c < model.bodies[limb.first_body].subtree_end; ++c)
    names.push_back(model.bodies[c].joint_name);
  std::string p = commonPrefix(names);
  auto trim = [&p] {
    while (!p.empty() && (p.back() == '_' || p.back() == '-' || p.back() == '.')) p.pop_back();
  };
  trim();
  if (p.size() > 5 && p.compare(p.size() - 5, 5, "joint") == 0) p.resize(p.size() - 5);  // "arm_joint1..6"
  trim();
  return p.empty() || names.size() == 1 ? model.bodies[limb.first_body].name : p;
}

void assignRoles(std::vector<Limb*>& legs, const RobotModel& model, const VecX& q) {
  RobotData data(model);
  forwardKinematics(model, data, q);
  auto position = [&](const Limb* l) { return framePlacement(model, data, model.frameId(l->foot)).p; };
  double mean_x = 0.0;
  for (const Limb* l : legs) mean_x += position(l).x() / static_cast<double>(legs.size());
  for (Limb* l : legs) {
    const Vec3 p = position(l);
    const std::string side = p.y() >= 0.0 ? "L" : "R";
    l->role = legs.size() == 4 ? (p.x() >= mean_x ? "F" : "H") + side : legs.size() == 2 ? side : "";
  }
  static const std::vector<std::string> order = {"FL", "FR", "HL", "HR", "L", "R"};
  auto rank = [&](const Limb* l) { return std::find(order.begin(), order.end(), l->role) - order.begin(); };
  std::stable_sort(legs.begin(), legs.end(), [&](const Limb* a, const Limb* b) { return rank(a) < rank(b); });
  std::vector<std::string> roles;
  for (const Limb* l : legs) roles.push_back(l->role);
  if (legs.size() == 4 && roles != std::vector<std::string>{"FL", "FR", "HL", "HR"})
    for (Limb* l : legs) l->role.clear();  // not two front and two hind feet, left and right
}

}  // namespace

std::vector<const Limb*> RobotAnatomy::legs() const {
  std::vector<const Limb*> out;
  for (const Limb& l : limbs)
    if (l.leg) out.push_back(&l);
  return out;
}

double footDepth(const RobotModel& model, const VecX& q, const std::string& foot,
                 const ContactSphere& sphere) {
  RobotData data(model);
  forwardKinematics(model, data, q);
  const Transform T = framePlacement(model, data, model.frameId(foot));
  return -(T.act(sphere.centre).z() - sphere.radius);
}

bool findSole(const RobotModel& model, const VecX& q,
              const std::map<std::string, std::vector<CollisionShape>>& shapes, Limb& leg) {
  constexpr double kLevel = 0.999;    // cosine between the box's and the foot frame's axes
  constexpr double kSmallest = 0.04;  // [m] a sole side below this is a point foot
  RobotData data(model);
  forwardKinematics(model, data, q);
  const Frame& foot = model.frames[static_cast<std::size_t>(model.frameId(leg.foot))];
  const Transform world_foot = framePlacement(model, data, model.frameId(leg.foot));
  if (world_foot.R(2, 2) < kLevel) return false;  // the foot frame is not upright when standing
  double lowest = 1e9;
  for (const Frame& f : model.frames) {
    if (f.body != foot.body) continue;  // the foot's link and those welded to it
    const auto it = shapes.find(f.name);
    if (it == shapes.end()) continue;
    for (const CollisionShape& shape : it->second) {
      if (shape.kind != CollisionShape::Kind::Box) continue;
      const Transform foot_box = foot.placement.inverse() * f.placement * shape.origin;
      if (std::abs(foot_box.R(0, 0)) < kLevel || std::abs(foot_box.R(2, 2)) < kLevel) continue;
      const Vec3 half = shape.size.cwiseAbs();
      if (2.0 * half.x() < kSmallest || 2.0 * half.y() < kSmallest) continue;
      const Vec3 bottom = foot_box.p - Vec3(0.0, 0.0, half.z());
      const double z = world_foot.act(bottom).z();
      if (z >= lowest) continue;
      lowest = z;
      leg.flat = true;
      leg.sole.centre = bottom;
      leg.sole.length = 2.0 * half.x();
      leg.sole.width = 2.0 * half.y();
      leg.sole_thickness = 2.0 * half.z();
    }
  }
  return leg.flat;
}

RobotAnatomy findAnatomy(const RobotModel& model, const VecX& q,
                         const std::map<std::string, std::vector<CollisionShape>>& shapes,
                         const std::vector<std::string>& given_feet, double guess_radius) {
  if (model.base != BaseType::Floating)
    throw ModelError(model.source +
                     ": a legged robot needs a floating base (the root link is fixed to the world)");
  for (const auto& f : given_feet)
    if (!model.hasFrame(f))
      throw ModelError(model.source + ": --feet: '" + f +
                       "' is not a link; closest: " + closestNames(f, model.frameNames(), 3));
  // One forward kinematics at q for every candidate foot: its sphere and how low it reaches.
  RobotData data(model);
  forwardKinematics(model, data, q);
  static const std::vector<CollisionShape> no_shapes;
  std::vector<Limb> limbs;
  std::vector<double> depths;  // per limb: its foot's lowest point below the base origin
  for (int b = 1; b < static_cast<int>(model.bodies.size()); ++b) {
    if (model.bodies[b].parent != 0) continue;
    Limb limb;
    limb.first_body = b;
    for (int c = b; c < model.bodies[b].subtree_end; ++c)
      limb.joints.push_back(model.bodies[c].idx_v - model.nbase_v);
    limb.name = limbName(model, limb);
    // The foot: a given link on the limb, or the leaf link reaching lowest.
    double deepest = -1e9;
    for (const Frame& f : model.frames) {
      if (!model.isAncestorOrSelf(b, f.body)) continue;
      const bool given = std::find(given_feet.begin(), given_feet.end(), f.name) != given_feet.end();
      if (!given_feet.empty() ? !given : !f.leaf) continue;
      const Transform T = framePlacement(model, data, model.frameId(f.name));
      const auto it = shapes.find(f.name);
      const ContactSphere s =
          lowestContactSphere(it == shapes.end() ? no_shapes : it->second, T.R, guess_radius);
      const double depth = -(T.act(s.centre).z() - s.radius);
      if (depth > deepest) {
        deepest = depth;
        limb.foot = f.name;
        limb.sphere = s;
      }
    }
    limbs.push_back(limb);
    depths.push_back(deepest);
  }
  double lowest = -1e9;
  for (std::size_t i = 0; i < limbs.size(); ++i)
    if (!limbs[i].foot.empty()) lowest = std::max(lowest, depths[i]);
  const double tolerance = std::max(0.02, 0.15 * lowest);
  for (std::size_t i = 0; i < limbs.size(); ++i) {
    Limb& l = limbs[i];
    l.leg = !l.foot.empty() && (!given_feet.empty() || depths[i] >= lowest - tolerance);
    if (!l.leg) l.foot.clear();
  }
  std::vector<Limb*> legs;
  for (Limb& l : limbs)
    if (l.leg) legs.push_back(&l);
  if (legs.empty())
    throw ModelError(
        model.source +
        ": found no leg (no limb of the base has a leaf link below it); name the feet with --feet");
  assignRoles(legs, model, q);
  RobotAnatomy anatomy;
  for (Limb* l : legs) anatomy.limbs.push_back(*l);
  for (const Limb& l : limbs)
    if (!l.leg) anatomy.limbs.push_back(l);
  return anatomy;
}

}  // namespace dwmpc::app
