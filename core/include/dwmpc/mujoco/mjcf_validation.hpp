#pragma once
// Whether MuJoCo accepts an MJCF text: what `dwmpc model mjcf` checks before it writes one,
// so that a model MuJoCo refuses is an error at once, not a failed simulation later.
#include <string>

namespace dwmpc {

/// Empty when MuJoCo compiles the MJCF; else MuJoCo's message. Meshes and other assets the
/// text references are not loaded (the generated MJCF has none).
std::string mujocoRefusal(const std::string& mjcf_text);

}  // namespace dwmpc
