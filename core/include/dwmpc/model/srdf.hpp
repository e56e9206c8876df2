#pragma once
// The parts of an SRDF (MoveIt's semantic robot description) that dwmpc reads: named
// joint postures (<group_state>), e.g. a standing pose.

#include <string>
#include <vector>

namespace dwmpc {

struct SrdfPosture {
  std::string name, group;
  std::vector<std::pair<std::string, double>> joints;  // one-value joints, as written
  std::vector<double> root;  // a multi-value joint (the floating base: x y z qx qy qz qw), if any
};

/// The file's <group_state> elements in file order. Throws ModelError naming the file
/// and the element for XML that does not parse or a joint value that is not a number.
std::vector<SrdfPosture> loadSrdfPostures(const std::string& path);

}  // namespace dwmpc
