#pragma once
// Private to core: what the loader checks of a URDF before urdfdom reads it. urdfdom
// parses numbers leniently and demotes some errors to log messages (dropping the element),
// and TinyXML parses recursively: every check here turns such input into an error naming
// the file, the element and what was expected.

#include <cstddef>
#include <string>

class TiXmlElement;

namespace dwmpc::detail {

/// Bounds on the input, far above any robot's, so that a hostile file is refused before
/// it costs memory, time or stack.
constexpr std::size_t kMaxUrdfBytes = 64u << 20;
constexpr int kMaxTreeDepth = 1000;     // links from the root to a leaf
constexpr int kMaxMovingJoints = 1000;  // the dense mass matrix is checked at load

/// Every numeric attribute the model uses is finite, in range and complete; joints name
/// links that exist; no link has two parents; the joints form no cycle; limits are ordered.
void checkUrdfDocument(const TiXmlElement& robot, const std::string& source);

}  // namespace dwmpc::detail
