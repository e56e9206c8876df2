#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/robot_data.hpp>
#include <dwmpc/util/strings.hpp>
#include <set>

#include "urdf_checks.hpp"
#include "urdf_tree.hpp"

namespace dwmpc {

namespace {

thread_local std::vector<std::string> g_last_warnings;

/// Mass, first moment and inertia about the body origin, all in the body frame, so that
/// merging links is a sum.
struct InertiaSum {
  double mass = 0.0;
  Vec3 first_moment = Vec3::Zero();
  Mat3 inertia_origin = Mat3::Zero();

  void add(double m, const Vec3& c, const Mat3& Ic) {
    mass += m;
    first_moment += m * c;
    inertia_origin += Ic + m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  }
};

/// A negative principal moment within this fraction of the inertia's trace is round-off.
constexpr double kRoundoffMoment = 1e-6;

void validateInertial(const urdf::Inertial& in, const std::string& link, const std::string& source,
                      bool balance, std::vector<std::string>& warnings) {
  const std::string where = source + ": link '" + link + "' <inertial>";
  if (!std::isfinite(in.mass) || in.mass < 0.0)
    throw ModelError(where + " <mass value>: " + std::to_string(in.mass) + ", expected a finite value >= 0");
  const Mat3 I = detail::statedInertia(in);
  if (!I.allFinite()) throw ModelError(where + " <inertia>: entries must be finite");
  const Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  const Vec3 ev = es.eigenvalues();
  const double tol = 1e-9 * std::max(1e-12, ev.cwiseAbs().maxCoeff());
  char text[160];
  std::snprintf(text, sizeof(text), "principal moments %.6g, %.6g, %.6g", ev[0], ev[1], ev[2]);
  const std::string moments = text;
  // CAD exports round near-zero moments to a few digits; a negative of that size is round-off.
  const double roundoff = kRoundoffMoment * ev.sum();
  if (ev.minCoeff() < -tol && ev.minCoeff() >= -roundoff)
    warnings.push_back(where + " <inertia>: " + moments + ": the negative one is round-off (within " +
                       std::to_string(kRoundoffMoment) + " of the trace) and is taken as 0");
  else if (ev.minCoeff() < -tol)
    throw ModelError(where + " <inertia>: not positive definite (" + moments + "; expected all >= 0)");
  // A real body has each principal moment at most the sum of the other two; CAD exports
  // sometimes do not. Dynamics stay well defined, so this only warns.
  if (ev[0] + ev[1] < ev[2] - tol)
    warnings.push_back(where + " <inertia>: not physically realisable (" + moments +
                       "; the largest exceeds the sum of the other two); " +
                       (balance ? "raised to the sum" : "MuJoCo will reject it"));
}

class TreeBuilder {
 public:
  TreeBuilder(const detail::UrdfTree& tree, const UrdfOptions& options, RobotModel& model)
      : tree_(tree), options_(options), model_(model) {}

  void build() {
    const auto root = tree_.model->getRoot();
    Body b;
    b.name = root->name;
    model_.bodies.push_back(b);
    sums_.emplace_back();
    visitTree(*root);
    for (std::size_t i = 0; i < model_.bodies.size(); ++i) {
      Body& body = model_.bodies[i];
      const InertiaSum& s = sums_[i];
      body.mass = s.mass;
      body.com = s.mass > 0.0 ? Vec3(s.first_moment / s.mass) : Vec3::Zero();
      body.inertia = s.inertia_origin -
                     s.mass * (body.com.squaredNorm() * Mat3::Identity() - body.com * body.com.transpose());
    }
  }

 private:
  /// A link to visit: reached through `joint` (none for the root) from the body
  /// `parent_body`, at T in that body's frame (the joint's origin when the joint is kept).
  struct Pending {
    const urdf::Link* link;
    const urdf::Joint* joint;
    int parent_body;
    Transform T;
  };

  /// Depth first, children in the URDF's order, with an explicit stack (a long chain must
  /// not exhaust the call stack): bodies and frames come out in the recursive pre-order.
  void visitTree(const urdf::Link& root) {
    std::vector<Pending> open{{&root, nullptr, 0, Transform()}};
    while (!open.empty()) {
      const Pending at = open.back();
      open.pop_back();
      int body = at.parent_body;
      Transform T_body_link = at.T;
      if (at.joint && detail::isKeptJoint(*at.joint, options_)) {
        body = addJointBody(*at.joint, *at.link, at.parent_body, at.T);
        T_body_link = Transform();
      }
      const urdf::Link& link = *at.link;
      model_.frames.push_back({link.name, body, T_body_link, link.child_links.empty()});
      if (link.inertial && link.inertial->mass == 0.0) {
        // No mass, no inertia (I = integral of r^2 dm): a URDF that gives one anyway has
        // it left out, as the MJCF writer and MuJoCo do.
        if (!detail::statedInertia(*link.inertial).isZero(0.0))
          warnings_->push_back(
              tree_.source + ": link '" + link.name +
              "' <inertial>: mass 0 with a non-zero inertia; the inertia is left out (a body "
              "without mass has none)");
      } else if (link.inertial) {
        validateInertial(*link.inertial, link.name, tree_.source, options_.balance_inertia, *warnings_);
        const Transform T = T_body_link * detail::toTransform(link.inertial->origin);
        const auto& in = *link.inertial;
        const Mat3 I = detail::linkInertia(in, options_.balance_inertia);
        sums_[body].add(in.mass, T.p, T.R * I * T.R.transpose());
      }
      for (auto it = link.child_joints.rbegin(); it != link.child_joints.rend(); ++it) {
        const urdf::Joint& joint = **it;
        const auto child = tree_.model->getLink(joint.child_link_name);
        if (!child) continue;
        checkJointType(joint);
        Transform T_joint = T_body_link * detail::toTransform(joint.parent_to_joint_origin_transform);
        if (!detail::isKeptJoint(joint, options_)) {
          double q = 0.0;
          if (auto l = options_.locked_positions.find(joint.name); l != options_.locked_positions.end())
            q = l->second;
          T_joint = T_joint * detail::jointMotion(joint, q);
        }
        open.push_back({child.get(), &joint, body, T_joint});
      }
    }
  }

  /// A body for a kept joint; returns its index.
  int addJointBody(const urdf::Joint& joint, const urdf::Link& child, int parent, const Transform& T_joint) {
    const Vec3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-12))
      throw ModelError(tree_.source + ": joint '" + joint.name +
                       "' <axis xyz>: zero vector, expected a direction");
    if (static_cast<int>(model_.bodies.size()) > detail::kMaxMovingJoints)
      throw ModelError(tree_.source + ": more than " + std::to_string(detail::kMaxMovingJoints) +
                       " moving joints (lock some with --joints)");
    Body b;
    b.name = child.name;
    b.parent = parent;
    b.joint_name = joint.name;
    b.joint_type = joint.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    b.axis = axis.normalized();
    b.placement = T_joint;
    if (joint.limits) {
      if (joint.type != urdf::Joint::CONTINUOUS && joint.limits->lower < joint.limits->upper) {
        b.lower = joint.limits->lower;
        b.upper = joint.limits->upper;
      }
      if (joint.limits->effort > 0) b.effort = joint.limits->effort;
      if (joint.limits->velocity > 0) b.velocity = joint.limits->velocity;
    }
    if (joint.mimic)
      warnings_->push_back(tree_.source + ": joint '" + joint.name +
                           "' <mimic> is ignored; it moves independently");
    model_.bodies.push_back(b);
    sums_.emplace_back();
    return static_cast<int>(model_.bodies.size()) - 1;
  }

  void checkJointType(const urdf::Joint& joint) const {
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
      case urdf::Joint::FIXED:
        return;
      case urdf::Joint::FLOATING:
      case urdf::Joint::PLANAR:
        throw ModelError(tree_.source + ": joint '" + joint.name +
                         "' has type floating/planar, which is supported only as the root "
                         "(expected revolute, continuous, prismatic or fixed)");
      default:
        throw ModelError(tree_.source + ": joint '" + joint.name + "' has an unknown type");
    }
  }

 public:
  std::vector<std::string>* warnings_ = nullptr;

 private:
  const detail::UrdfTree& tree_;
  const UrdfOptions& options_;
  RobotModel& model_;
  std::vector<InertiaSum> sums_;
};

void checkNames(const detail::UrdfTree& tree, const UrdfOptions& options) {
  std::vector<std::string> moving;
  for (const auto& [name, j] : tree.model->joints_)
    if (detail::isMovingJoint(*j)) moving.push_back(name);
  auto check = [&](const std::string& n, const char* what) {
    for (const auto& m : moving)
      if (m == n) return;
    throw ModelError(tree.source + ": " + what + " '" + n +
                     "' is not a moving joint of the model (closest: " + closestNames(n, moving) + ")");
  };
  for (const auto& n : options.keep_joints) check(n, "joint to keep");
  for (const auto& [n, q] : options.locked_positions) check(n, "locked joint");
}

void checkMassMatrix(RobotModel& model) {
  RobotData data(model);
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    double m = 0.0, inertia = 0.0;
    for (int k = static_cast<int>(i); k < model.bodies[i].subtree_end; ++k) {
      m += model.bodies[k].mass;
      inertia += model.bodies[k].inertia.trace();
    }
    if (m <= 0.0 && inertia <= 0.0)
      throw ModelError(model.source + ": joint '" + model.bodies[i].joint_name +
                       "' moves links without mass or inertia (link '" + model.bodies[i].name +
                       "' and below); the mass matrix would be singular");
  }
  crba(model, data, model.neutral());
  Eigen::LLT<MatX> llt(data.M);
  if (llt.info() != Eigen::Success)
    throw ModelError(model.source +
                     ": the mass matrix is singular at the neutral configuration; "
                     "check the masses and inertias (a floating base needs mass and inertia)");
}

}  // namespace

RobotModel loadUrdfString(const std::string& xml, const std::string& source, const UrdfOptions& options) {
  detail::UrdfTree tree = detail::parseUrdfTree(xml, source, options);
  checkNames(tree, options);
  RobotModel model;
  model.name = tree.model->getName();
  model.source = source;
  const std::string root = tree.model->getRoot()->name;
  model.base = options.base == BaseChoice::Fixed ? BaseType::Fixed
               : options.base == BaseChoice::Floating
                   ? BaseType::Floating
                   : (root == "world" ? BaseType::Fixed : BaseType::Floating);
  TreeBuilder builder(tree, options, model);
  builder.warnings_ = &tree.warnings;
  builder.build();
  model.finalize();
  checkMassMatrix(model);
  g_last_warnings = tree.warnings;
  for (const auto& w : tree.warnings) spdlog::warn("{}", w);
  return model;
}

RobotModel loadUrdf(const std::string& path, const UrdfOptions& options) {
  return loadUrdfString(detail::readTextFile(path, "URDF"), path, options);
}

const std::vector<std::string>& lastUrdfWarnings() { return g_last_warnings; }

}  // namespace dwmpc
