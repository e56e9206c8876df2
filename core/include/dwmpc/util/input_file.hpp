#pragma once
// Checks made of an input file before it is read: a directory, a device or a file larger
// than a bound is refused with a message naming it, so that a hostile path (a directory,
// /dev/zero) costs neither memory nor time.

#include <cstdint>
#include <string>

namespace dwmpc {

/// Empty when `path` is a regular file of at most max_bytes; else what is wrong, naming
/// the path and `what` was expected (e.g. "URDF", "TOML").
std::string inputFileProblem(const std::string& path, const std::string& what, std::uintmax_t max_bytes);

}  // namespace dwmpc
