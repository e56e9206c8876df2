#include "urdf_checks.hpp"

#include <tinyxml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/util/strings.hpp>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace dwmpc::detail {

namespace {

/// What a numeric attribute must hold: its count of numbers and their range.
struct NumberRule {
  int count;
  double min, max;
  const char* unit;
};

constexpr NumberRule kPosition{3, -1e3, 1e3, "metres"};
constexpr NumberRule kAngles{3, -1e3, 1e3, "radians"};
constexpr NumberRule kDirection{3, -1e6, 1e6, ""};
constexpr NumberRule kMass{1, 0.0, 1e6, "kg"};
constexpr NumberRule kInertiaEntry{1, -1e6, 1e6, "kg m^2"};
constexpr NumberRule kPositionLimit{1, -1e6, 1e6, ""};
constexpr NumberRule kRateLimit{1, 0.0, 1e9, ""};
constexpr NumberRule kDamping{1, 0.0, 1e6, ""};

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string expectation(const NumberRule& r) {
  std::string what = r.count == 1 ? "a finite number" : std::to_string(r.count) + " finite numbers";
  what += " in [" + numberText(r.min) + ", " + numberText(r.max) + "]";
  if (*r.unit) what += std::string(" ") + r.unit;
  return what;
}

/// Parses the attribute's text as exactly rule.count numbers in range, or throws naming
/// `where` (the element, its tag left open: "link 'l' <inertial> <mass") and the attribute.
std::vector<double> numbers(const char* text, const NumberRule& rule, const std::string& where,
                            const char* attribute) {
  const std::string at = where + " " + attribute + "=\"" + text + "\">: ";
  std::vector<double> out;
  const char* p = text;
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (!*p) break;
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p || (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r'))
      throw ModelError(at + "not a number (expected " + expectation(rule) + ")");
    if (!std::isfinite(v) || v < rule.min || v > rule.max)
      throw ModelError(at + numberText(v) + " is out of range (expected " + expectation(rule) + ")");
    out.push_back(v);
    p = end;
  }
  if (static_cast<int>(out.size()) != rule.count)
    throw ModelError(at + std::to_string(out.size()) + " numbers (expected " + expectation(rule) + ")");
  return out;
}

/// Checks the listed attributes of `element` (those present: urdfdom supplies the defaults).
void checkAttributes(const TiXmlElement* element, const std::string& where,
                     std::initializer_list<std::pair<const char*, NumberRule>> attributes) {
  if (!element) return;
  for (const auto& [name, rule] : attributes)
    if (const char* text = element->Attribute(name)) numbers(text, rule, where, name);
}

void checkOrigin(const TiXmlElement* parent, const std::string& where) {
  for (auto* o = parent->FirstChildElement("origin"); o; o = o->NextSiblingElement("origin"))
    checkAttributes(o, where + " <origin", {{"xyz", kPosition}, {"rpy", kAngles}});
}

void checkLink(const TiXmlElement& link, const std::string& where) {
  if (const TiXmlElement* in = link.FirstChildElement("inertial")) {
    const std::string w = where + " <inertial>";
    checkOrigin(in, w);
    const TiXmlElement* mass = in->FirstChildElement("mass");
    if (!mass || !mass->Attribute("value"))
      throw ModelError(w + " <mass value>: missing (expected " + expectation(kMass) + ")");
    checkAttributes(mass, w + " <mass", {{"value", kMass}});
    const TiXmlElement* inertia = in->FirstChildElement("inertia");
    if (!inertia) throw ModelError(w + " <inertia>: missing (expected ixx ixy ixz iyy iyz izz)");
    for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
      const char* text = inertia->Attribute(a);
      if (!text)
        throw ModelError(w + " <inertia " + a + ">: missing (expected " + expectation(kInertiaEntry) + ")");
      numbers(text, kInertiaEntry, w + " <inertia", a);
    }
  }
  for (const char* geometry : {"visual", "collision"})
    for (auto* g = link.FirstChildElement(geometry); g; g = g->NextSiblingElement(geometry))
      checkOrigin(g, where + " <" + geometry + ">");
}

void checkJoint(const TiXmlElement& joint, const std::string& where) {
  checkOrigin(&joint, where);
  checkAttributes(joint.FirstChildElement("axis"), where + " <axis", {{"xyz", kDirection}});
  checkAttributes(joint.FirstChildElement("dynamics"), where + " <dynamics",
                  {{"damping", kDamping}, {"friction", kDamping}});
  if (const TiXmlElement* limit = joint.FirstChildElement("limit")) {
    const std::string w = where + " <limit";
    checkAttributes(limit, w, {{"effort", kRateLimit}, {"velocity", kRateLimit}});
    const char* lo = limit->Attribute("lower");
    const char* hi = limit->Attribute("upper");
    const double lower = lo ? numbers(lo, kPositionLimit, w, "lower")[0] : 0.0;
    const double upper = hi ? numbers(hi, kPositionLimit, w, "upper")[0] : 0.0;
    if (lo && hi && lower > upper)
      throw ModelError(w + ">: lower " + numberText(lower) + " > upper " + numberText(upper) +
                       " (expected lower <= upper)");
  }
}

std::string linkOf(const TiXmlElement& joint, const char* which) {
  const TiXmlElement* e = joint.FirstChildElement(which);
  const char* name = e ? e->Attribute("link") : nullptr;
  return name ? name : "";
}

/// Links and joints by name; a name given twice is an error.
struct Names {
  std::map<std::string, const TiXmlElement*> links, joints;
};

Names collectNames(const TiXmlElement& robot, const std::string& source) {
  Names n;
  const auto collect = [&](const char* tag, std::map<std::string, const TiXmlElement*>& into) {
    for (auto* e = robot.FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
      const std::string at = source + ":" + std::to_string(e->Row()) + ": ";
      const char* name = e->Attribute("name");
      if (!name || !*name) throw ModelError(at + "<" + tag + "> without a name");
      if (!into.emplace(name, e).second)
        throw ModelError(at + tag + " '" + name + "' is defined twice (expected unique " + tag + " names)");
    }
  };
  collect("link", n.links);
  collect("joint", n.joints);
  return n;
}

std::vector<std::string> keys(const std::map<std::string, const TiXmlElement*>& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

/// Joints name existing links, each link has at most one parent joint, the joints form
/// no cycle and no chain deeper than kMaxTreeDepth.
void checkTopology(const Names& n, const std::string& source) {
  std::map<std::string, std::string> parent_joint;  // child link -> joint
  std::map<std::string, std::string> parent_link;   // child link -> parent link
  const std::vector<std::string> link_names = keys(n.links);
  for (const auto& [joint, e] : n.joints) {
    const std::string where = source + ": joint '" + joint + "'";
    for (const char* which : {"parent", "child"}) {
      const std::string link = linkOf(*e, which);
      if (link.empty()) throw ModelError(where + " <" + which + " link>: missing (expected a link's name)");
      if (!n.links.count(link))
        throw ModelError(where + " <" + which + " link=\"" + link +
                         "\">: no such link in the file (closest: " + closestNames(link, link_names) + ")");
    }
    const std::string child = linkOf(*e, "child"), parent = linkOf(*e, "parent");
    if (child == parent) throw ModelError(where + ": parent and child are the same link '" + child + "'");
    if (auto [it, fresh] = parent_joint.emplace(child, joint); !fresh)
      throw ModelError(source + ": link '" + child + "' is the child of joints '" + it->second + "' and '" +
                       joint + "' (expected one parent joint per link: a URDF is a tree)");
    parent_link[child] = parent;
  }
  // Depth of every link by walking up to a root; a walk that meets itself is a cycle.
  std::map<std::string, int> depth;
  for (const auto& [start, e] : n.links) {
    std::vector<std::string> path;
    std::set<std::string> on_path;
    std::string l = start;
    while (!depth.count(l)) {
      if (!on_path.insert(l).second) {
        std::string cycle;
        for (auto it = std::find(path.begin(), path.end(), l); it != path.end(); ++it)
          cycle += "'" + parent_joint.at(*it) + "' -> ";
        throw ModelError(source + ": the joints " + cycle + "... form a cycle through link '" + l +
                         "' (expected a tree)");
      }
      path.push_back(l);
      const auto up = parent_link.find(l);
      if (up == parent_link.end()) {
        depth[l] = 0;
        path.pop_back();
        break;
      }
      l = up->second;
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      const int d = depth.at(parent_link.at(*it)) + 1;
      if (d > kMaxTreeDepth)
        throw ModelError(source + ": link '" + *it + "' is " + std::to_string(d) +
                         " links below its root (at most " + std::to_string(kMaxTreeDepth) + " supported)");
      depth[*it] = d;
    }
  }
}

}  // namespace

void checkUrdfDocument(const TiXmlElement& robot, const std::string& source) {
  const Names n = collectNames(robot, source);
  for (const auto& [name, e] : n.links) checkLink(*e, source + ": link '" + name + "'");
  for (const auto& [name, e] : n.joints) checkJoint(*e, source + ": joint '" + name + "'");
  checkTopology(n, source);
}

}  // namespace dwmpc::detail
