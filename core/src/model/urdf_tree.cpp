#include "urdf_tree.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/util/input_file.hpp>
#include <dwmpc/util/strings.hpp>
#include <fstream>
#include <set>
#include <sstream>

#include "urdf_checks.hpp"
#include "xml_guard.hpp"

namespace dwmpc::detail {

namespace {

/// Collects urdfdom's console_bridge messages so that they reach our error message
/// instead of stderr. urdfdom logs some failures as errors and goes on without the element
/// (an unparseable inertial, say): those are kept apart and refuse the file.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors.push_back(text);
    else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      messages.push_back(text);
  }
  std::vector<std::string> messages, errors;
};

struct LinkGraph {
  std::map<std::string, TiXmlElement*> links;
  std::map<std::string, std::string> parent_of;              // child link -> parent link
  std::map<std::string, std::vector<std::string>> children;  // parent link -> child links
  std::map<std::string, TiXmlElement*> joint_of_child;       // child link -> joint element
};

LinkGraph readGraph(TiXmlElement* robot) {
  LinkGraph g;
  for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link"))
    if (const char* n = e->Attribute("name")) g.links[n] = e;
  for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    auto* p = e->FirstChildElement("parent");
    auto* c = e->FirstChildElement("child");
    const char* pn = p ? p->Attribute("link") : nullptr;
    const char* cn = c ? c->Attribute("link") : nullptr;
    if (!pn || !cn) continue;  // checkUrdfDocument has refused it
    g.parent_of[cn] = pn;
    g.children[pn].push_back(cn);
    g.joint_of_child[cn] = e;
  }
  return g;
}

std::set<std::string> subtreeOf(const LinkGraph& g, const std::string& root) {
  std::set<std::string> out;
  std::vector<std::string> open{root};  // iterative: a long chain must not exhaust the stack
  while (!open.empty()) {
    const std::string l = std::move(open.back());
    open.pop_back();
    if (!out.insert(l).second) continue;
    if (auto it = g.children.find(l); it != g.children.end())
      open.insert(open.end(), it->second.begin(), it->second.end());
  }
  return out;
}

std::vector<std::string> keysOf(const std::map<std::string, TiXmlElement*>& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

/// Whether a link and everything below it has no mass and no inertia.
bool massless(const urdf::Link& link) {
  if (link.inertial && (link.inertial->mass > 0.0 || statedInertia(*link.inertial).trace() > 0.0))
    return false;
  for (const auto& child : link.child_links)
    if (child && !massless(*child)) return false;
  return true;
}

/// A joint that moves only links without mass or inertia (a gripper's fingers described
/// without inertials) would make the mass matrix singular: it is locked at 0, with a
/// warning naming it, as if the user had left it out of --joints.
void lockMasslessJoints(UrdfTree& tree) {
  for (const auto& [name, joint] : tree.model->joints_) {
    if (!isMovingJoint(*joint)) continue;
    const auto child = tree.model->getLink(joint->child_link_name);
    if (!child || !massless(*child)) continue;
    joint->type = urdf::Joint::FIXED;
    tree.warnings.push_back(tree.source + ": joint '" + name +
                            "' moves only links without mass or inertia (link '" + child->name +
                            "' and below): locked at 0");
  }
}

}  // namespace

std::string readTextFile(const std::string& path, const std::string& what) {
  if (const std::string problem = inputFileProblem(path, what, kMaxUrdfBytes); !problem.empty())
    throw ModelError(problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError("cannot open " + what + " file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

UrdfTree parseUrdfTree(const std::string& xml, const std::string& source, const UrdfOptions& options) {
  UrdfTree tree;
  tree.source = source;
  if (xml.size() > kMaxUrdfBytes)
    throw ModelError(source + ": " + std::to_string(xml.size()) + " bytes (a URDF is at most " +
                     std::to_string(kMaxUrdfBytes >> 20) + " MiB)");
  checkXmlInput(xml, source);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw ModelError(source + ":" + std::to_string(doc.ErrorRow()) + ":" + std::to_string(doc.ErrorCol()) +
                     ": malformed XML: " + doc.ErrorDesc());
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ModelError(source + ": no <robot> element: not a URDF file");

  checkUrdfDocument(*robot, source);

  // Choose the root and drop every link that is not below it.
  const LinkGraph g = readGraph(robot);
  if (g.links.empty()) throw ModelError(source + ": <robot> has no <link> element");
  std::string root = options.root_link;
  if (!root.empty()) {
    if (!g.links.count(root))
      throw ModelError(source + ": root link '" + root +
                       "' not found (closest: " + closestNames(root, keysOf(g.links)) + ")");
  } else {
    std::vector<std::string> roots, stray;
    for (const auto& [name, e] : g.links) {
      if (g.parent_of.count(name)) continue;
      (g.children.count(name) ? roots : stray).push_back(name);
    }
    if (roots.size() > 1) {
      std::string list;
      for (const auto& r : roots) list += (list.empty() ? "'" : ", '") + r + "'";
      throw ModelError(source + ": several root links (" + list + "); name one as the root link");
    }
    root = roots.empty() ? (stray.empty() ? g.links.begin()->first : stray.front()) : roots.front();
  }
  const std::set<std::string> keep = subtreeOf(g, root);
  for (const auto& [name, e] : g.links) {
    if (keep.count(name)) continue;
    tree.warnings.push_back(source + ": ignoring link '" + name +
                            "', which is not connected below the root link '" + root + "'");
    robot->RemoveChild(e);
  }
  for (const auto& [child, e] : g.joint_of_child) {
    if (keep.count(child) && child != root) continue;
    robot->RemoveChild(e);
  }

  TiXmlPrinter printer;
  doc.Accept(&printer);
  CapturingOutput capture;
  console_bridge::useOutputHandler(&capture);
  try {
    tree.model = urdf::parseURDF(printer.Str());
  } catch (const std::exception& e) {
    capture.messages.push_back(e.what());
    tree.model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  if (tree.model && !capture.errors.empty()) {
    std::string why;
    for (const auto& m : capture.errors) why += (why.empty() ? "" : "; ") + m;
    throw ModelError(source + ": invalid URDF: " + why);
  }
  capture.messages.insert(capture.messages.end(), capture.errors.begin(), capture.errors.end());
  if (!tree.model) {
    std::string why;
    for (const auto& m : capture.messages) why += (why.empty() ? "" : "; ") + m;
    throw ModelError(source + ": invalid URDF: " + (why.empty() ? "urdfdom rejected it" : why));
  }
  for (const auto& m : capture.messages) tree.warnings.push_back(source + ": " + m);
  lockMasslessJoints(tree);
  return tree;
}

Transform toTransform(const urdf::Pose& pose) {
  Transform t;
  t.p = Vec3(pose.position.x, pose.position.y, pose.position.z);
  Quat q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  t.R = q.normalized().toRotationMatrix();
  return t;
}

Vec3 realisableMoments(Vec3 moments, bool balance) {
  // Round-off negatives (the loader refuses larger ones) are taken as 0.
  moments = moments.cwiseMax(0.0);
  if (balance && moments[2] > moments[0] + moments[1]) moments[2] = moments[0] + moments[1];
  return moments;
}

Mat3 statedInertia(const urdf::Inertial& in) {
  Mat3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return I;
}

Mat3 linkInertia(const urdf::Inertial& in, bool balance) {
  const Mat3 I = statedInertia(in);
  const Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  const Vec3 moments = realisableMoments(es.eigenvalues(), balance);
  if (moments == es.eigenvalues()) return I;
  return es.eigenvectors() * moments.asDiagonal() * es.eigenvectors().transpose();
}

bool isMovingJoint(const urdf::Joint& joint) { return joint.type != urdf::Joint::FIXED; }

bool isKeptJoint(const urdf::Joint& joint, const UrdfOptions& options) {
  if (!isMovingJoint(joint)) return false;
  if (options.keep_joints.empty()) return !options.locked_positions.count(joint.name);
  for (const auto& n : options.keep_joints)
    if (n == joint.name) return true;
  return false;
}

Transform jointMotion(const urdf::Joint& joint, double q) {
  Transform t;
  const Vec3 axis = Vec3(joint.axis.x, joint.axis.y, joint.axis.z).normalized();
  if (joint.type == urdf::Joint::PRISMATIC)
    t.p = axis * q;
  else if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS)
    t.R = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  return t;
}

}  // namespace dwmpc::detail
