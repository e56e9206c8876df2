#include "plot_script.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#ifndef DWMPC_SCRIPT_DIR
#define DWMPC_SCRIPT_DIR "scripts"
#endif

namespace dwmpc::app {

bool runPlotScript(const std::string& script_name, const std::string& out_dir) {
  namespace fs = std::filesystem;
  fs::path script = fs::path(DWMPC_SCRIPT_DIR) / script_name;
  if (!fs::exists(script)) script = fs::path("scripts") / script_name;
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out_dir + "'";
  if (fs::exists(script) && std::system(cmd.c_str()) == 0) return true;
  std::fprintf(stderr, "warning: plots not made (needs %s and Debian's python3-matplotlib)\n",
               script.string().c_str());
  return false;
}

}  // namespace dwmpc::app
