#pragma once
// Loads SubsystemSolver backends from shared libraries at run time. A backend called
// NAME lives in libdwmpc_backend_NAME.so and exports the entry points that
// DWMPC_REGISTER_BACKEND (plugins/include/dwmpc/plugin.hpp) defines. Search path, in
// order: directories added by the caller (e.g. from TOML), $DWMPC_PLUGIN_PATH
// (colon-separated), the build tree's plugin directory, the install's.

#include <dwmpc/solver/subsystem_solver.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace dwmpc {

/// Any failure to find or load a plugin; the message names the file.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A solver from a plugin. Keeps its library loaded for as long as it lives. Exceptions
/// that escape the plugin become PluginError (setOptions, setup) naming the file, or a
/// NumericalError status (rtiStep, solve): the control loop survives them.
using SolverHandle = std::unique_ptr<SubsystemSolver, std::function<void(SubsystemSolver*)>>;

struct BackendInfo {
  std::string name;
  std::string path;
};

class SolverRegistry {
 public:
  SolverRegistry();
  void addSearchPath(const std::string& directory);  // searched before the defaults
  std::vector<std::string> searchPath() const;
  /// The backends that come with dwmpc: the build tree's plugin directory when this
  /// library is the build tree's, else <the directory of libdwmpc_core>/dwmpc/plugins.
  static std::string bundledPluginDir();
  /// Backends found on the search path (first occurrence of each name wins).
  std::vector<BackendInfo> available() const;
  /// Creates the backend called name; throws PluginError listing what was found where.
  SolverHandle create(const std::string& name) const;
  /// Loads a plugin file directly.
  SolverHandle load(const std::string& path) const;

 private:
  std::vector<std::string> extra_;
};

}  // namespace dwmpc
