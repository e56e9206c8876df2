#pragma once
// What `dwmpc robot init` finds in a robot: its limbs (the subtrees of the floating base),
// which of them are legs (their lowest leaf link reaches the ground with the others'),
// their feet with contact spheres, and a role for each leg (front/hind, left/right).

#include <dwmpc/model/collision_shapes.hpp>
#include <dwmpc/model/foot_sole.hpp>
#include <dwmpc/model/robot_model.hpp>
#include <string>
#include <vector>

namespace dwmpc::app {

struct Limb {
  std::string name;         // the joints' common prefix without separators, or the first link
  int first_body = 0;       // the limb is the subtree of this body (a child of the base)
  std::vector<int> joints;  // 0..nj-1
  std::string foot;         // legs: the foot link
  bool leg = false;
  std::string role;      // legs: "FL", "FR", "HL", "HR" (quadrupeds), "L", "R" (bipeds), else ""
  ContactSphere sphere;  // legs: the foot's contact sphere
  bool flat = false;     // legs: a box under the foot, level when standing: a sole of four corners
  FootSole sole;         // in the foot frame
  double sole_thickness = 0.0;
};

struct RobotAnatomy {
  std::vector<Limb> limbs;  // legs first (in role order for quadrupeds and bipeds), then the others
  std::vector<const Limb*> legs() const;
  bool quadruped() const { return legs().size() == 4; }
};

/// The limbs of a floating-base model at configuration q (base at the origin). Feet: the
/// given links, or per limb the leaf link whose contact sphere reaches lowest; a limb is a
/// leg when that is within 15 % of the standing height (at least 2 cm) of the lowest foot.
/// Throws ModelError for a fixed base, a given foot that is no link, or no leg.
RobotAnatomy findAnatomy(const RobotModel& model, const VecX& q,
                         const std::map<std::string, std::vector<CollisionShape>>& shapes,
                         const std::vector<std::string>& given_feet, double guess_radius);

/// The flat sole of a foot at q: the bottom face of the lowest box on the foot's link or a link
/// welded to it, when the box is level, aligned with the foot frame and at least 4 cm on a side
/// (smaller: a point foot). False when there is none.
bool findSole(const RobotModel& model, const VecX& q,
              const std::map<std::string, std::vector<CollisionShape>>& shapes, Limb& leg);

/// The body that carries joint j (0..nj-1).
inline const Body& jointBody(const RobotModel& model, int j) {
  return model.bodies[model.dof_body[model.nbase_v + j]];
}

/// The height of a foot's lowest point below the base origin at q (base at the origin).
double footDepth(const RobotModel& model, const VecX& q, const std::string& foot,
                 const ContactSphere& sphere);

}  // namespace dwmpc::app
