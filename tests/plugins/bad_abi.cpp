// A plugin built for another ABI version: the registry must refuse it by name.
#include <dwmpc/plugin.hpp>

DWMPC_PLUGIN_EXPORT int dwmpc_plugin_abi_version() { return DWMPC_PLUGIN_ABI_VERSION + 41; }
DWMPC_PLUGIN_EXPORT const char* dwmpc_plugin_backend_name() { return "bad_abi"; }
DWMPC_PLUGIN_EXPORT dwmpc::SubsystemSolver* dwmpc_plugin_create() { return nullptr; }
DWMPC_PLUGIN_EXPORT void dwmpc_plugin_destroy(dwmpc::SubsystemSolver*) {}
