#pragma once
// What a backend plugin includes: the SubsystemSolver interface and the macro that
// exports its entry points. Build it with dwmpc_add_backend() (DwmpcPlugin.cmake) and
// drop the .so into a directory on the plugin search path; dwmpc does not need a rebuild.
//
//   class MySolver : public dwmpc::SubsystemSolver { ... };
//   DWMPC_REGISTER_BACKEND(MySolver, "mine")
//
// The ABI is C++: a plugin must be built with the same compiler family and standard
// library as dwmpc and against the same major dwmpc version; the registry refuses a
// plugin whose DWMPC_PLUGIN_ABI_VERSION differs from its own.

#include <dwmpc/solver/subsystem_solver.hpp>  // and DWMPC_PLUGIN_ABI_VERSION

#define DWMPC_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define DWMPC_REGISTER_BACKEND(SolverClass, backend_name)                                         \
  DWMPC_PLUGIN_EXPORT int dwmpc_plugin_abi_version() { return DWMPC_PLUGIN_ABI_VERSION; }         \
  DWMPC_PLUGIN_EXPORT const char* dwmpc_plugin_backend_name() { return backend_name; }            \
  DWMPC_PLUGIN_EXPORT dwmpc::SubsystemSolver* dwmpc_plugin_create() { return new SolverClass(); } \
  DWMPC_PLUGIN_EXPORT void dwmpc_plugin_destroy(dwmpc::SubsystemSolver* solver) { delete solver; }
