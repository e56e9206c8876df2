#include "plot_script.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#ifndef DWMPC_SCRIPT_DIR
#define DWMPC_SCRIPT_DIR "scripts"
#endif

namespace dwmpc::app {

namespace {
/// The plot scripts: an install's share/dwmpc/scripts next to the executable's bin/, else
/// the source tree the build came from, else ./scripts.
std::filesystem::path findScript(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "dwmpc" / "scripts" / name);
  candidates.push_back(fs::path(DWMPC_SCRIPT_DIR) / name);
  candidates.push_back(fs::path("scripts") / name);
  for (const auto& c : candidates)
    if (fs::exists(c)) return c;
  return candidates.back();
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
