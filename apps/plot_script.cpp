#include "plot_script.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#ifndef DWMPC_SCRIPT_DIR
#define DWMPC_SCRIPT_DIR "scripts"
#endif
#ifndef DWMPC_BUILD_BIN_DIR
#define DWMPC_BUILD_BIN_DIR ""
#endif

namespace dwmpc::app {

namespace {
/// The plot scripts: an install's share/dwmpc/scripts next to the executable's bin/; the
/// source tree's for the build tree's executable. Nothing else: an install moved elsewhere
/// uses its own, not those of a source tree that happens to remain.
std::filesystem::path findScript(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return fs::path("scripts") / name;
  if (exe.parent_path() == fs::weakly_canonical(DWMPC_BUILD_BIN_DIR, ec))
    return fs::path(DWMPC_SCRIPT_DIR) / name;
  return exe.parent_path().parent_path() / "share" / "dwmpc" / "scripts" / name;
}
}  // namespace

bool runPlotScript(const std::string& script_name, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const fs::path script = findScript(script_name);
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out_dir + "'";
  if (fs::exists(script) && std::system(cmd.c_str()) == 0) return true;
  std::fprintf(stderr, "warning: plots not made (needs %s and Debian's python3-matplotlib)\n",
               script.string().c_str());
  return false;
}

}  // namespace dwmpc::app
