#include <tinyxml.h>

#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/srdf.hpp>
#include <sstream>

#include "urdf_tree.hpp"
#include "xml_guard.hpp"

namespace dwmpc {

std::vector<SrdfPosture> loadSrdfPostures(const std::string& path) {
  const std::string text = detail::readTextFile(path, "SRDF");
  detail::checkXmlInput(text, path);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw ModelError(path + ": not XML (line " + std::to_string(doc.ErrorRow()) + "): " + doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot")
    throw ModelError(path + ": expected a <robot> element at the top of an SRDF");
  std::vector<SrdfPosture> postures;
  for (const TiXmlElement* s = robot->FirstChildElement("group_state"); s;
       s = s->NextSiblingElement("group_state")) {
    SrdfPosture p;
    p.name = s->Attribute("name") ? s->Attribute("name") : "";
    p.group = s->Attribute("group") ? s->Attribute("group") : "";
    const std::string where =
        path + ": <group_state name=\"" + p.name + "\"> (line " + std::to_string(s->Row()) + ")";
    if (p.name.empty()) throw ModelError(where + ": no name attribute");
    for (const TiXmlElement* j = s->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const char* name = j->Attribute("name");
      const char* value = j->Attribute("value");
      if (!name || !value) throw ModelError(where + ": a <joint> needs name and value attributes");
      std::istringstream in(value);
      std::vector<double> values;
      for (double x; in >> x;) values.push_back(x);
      if (values.empty() || !in.eof())
        throw ModelError(where + ": joint '" + name + "' value \"" + value + "\": expected numbers");
      if (values.size() == 1)
        p.joints.emplace_back(name, values[0]);
      else
        p.root = values;
    }
    postures.push_back(std::move(p));
  }
  return postures;
}

}  // namespace dwmpc
