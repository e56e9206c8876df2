#include <dlfcn.h>

#include <cstdlib>
#include <dwmpc/solver/solver_registry.hpp>
#include <filesystem>
#include <set>
#include <sstream>

#ifndef DWMPC_BUILD_PLUGIN_DIR
#define DWMPC_BUILD_PLUGIN_DIR ""
#endif
#ifndef DWMPC_INSTALL_PLUGIN_DIR
#define DWMPC_INSTALL_PLUGIN_DIR ""
#endif
#ifndef DWMPC_BUILD_CORE_DIR
#define DWMPC_BUILD_CORE_DIR ""
#endif

namespace dwmpc {

namespace {

namespace fs = std::filesystem;
const std::string kPrefix = "libdwmpc_backend_";

using AbiFn = int (*)();
using NameFn = const char* (*)();
using CreateFn = SubsystemSolver* (*)();
using DestroyFn = void (*)(SubsystemSolver*);

/// Forwards to the plugin's solver, turning escaping exceptions into errors naming the file.
class PluginSolver : public SubsystemSolver {
 public:
  PluginSolver(SubsystemSolver* inner, std::string path) : inner_(inner), path_(std::move(path)) {}
  std::string name() const override { return inner_->name(); }
  void setOptions(const SolverOptions& o) override {
    guard("setOptions", [&] { inner_->setOptions(o); });
  }
  void setup(StageNlp& p) override {
    guard("setup", [&] { inner_->setup(p); });
  }
  SolverStatus rtiStep(OcpTrajectory& w) override {
    return guarded([&] { return inner_->rtiStep(w); });
  }
  SolverStatus solve(OcpTrajectory& w) override {
    return guarded([&] { return inner_->solve(w); });
  }
  SolverStatus resolveStep(OcpTrajectory& w, const std::vector<VecX>& change) override {
    return guarded([&] { return inner_->resolveStep(w, change); });
  }
  void resetWarmStart() override {
    guard("resetWarmStart", [&] { inner_->resetWarmStart(); });
  }
  void setDiagnosticSink(DiagnosticSink sink) override {
    guard("setDiagnosticSink", [&] { inner_->setDiagnosticSink(std::move(sink)); });
  }
  // Every virtual function forwards: a default here would run instead of the plugin's own.
  void shiftWarmStart(int nodes) override {
    guard("shiftWarmStart", [&] { inner_->shiftWarmStart(nodes); });
  }
  bool dynamicsMultipliers(std::vector<VecX>& nu) const override {
    try {
      return inner_->dynamicsMultipliers(nu);
    } catch (const std::exception& e) {
      throw PluginError(path_ + ": dynamicsMultipliers failed: " + e.what());
    }
  }
  const SolverStatistics& statistics() const override { return inner_->statistics(); }
  SubsystemSolver* inner() const { return inner_; }

 private:
  template <typename F>
  void guard(const char* what, F&& f) {
    try {
      f();
    } catch (const SolverError& e) {
      throw SolverError(path_ + ": " + e.what());
    } catch (const std::exception& e) {
      throw PluginError(path_ + ": " + what + " failed: " + e.what());
    } catch (...) {
      throw PluginError(path_ + ": " + what + " failed with a non-standard exception");
    }
  }
  template <typename F>
  SolverStatus guarded(F&& f) {
    try {
      return f();
    } catch (...) {
      return SolverStatus::NumericalError;
    }
  }
  SubsystemSolver* inner_;
  std::string path_;
};

template <typename T>
T symbol(void* handle, const char* name, const std::string& path) {
  dlerror();
  void* s = dlsym(handle, name);
  if (!s) throw PluginError(path + ": not a dwmpc backend plugin: missing symbol " + name);
  return reinterpret_cast<T>(s);
}

}  // namespace

SolverRegistry::SolverRegistry() = default;

void SolverRegistry::addSearchPath(const std::string& directory) { extra_.push_back(directory); }

std::vector<std::string> SolverRegistry::searchPath() const {
  std::vector<std::string> out = extra_;
  if (const char* env = std::getenv("DWMPC_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string dir;
    while (std::getline(ss, dir, ':'))
      if (!dir.empty()) out.push_back(dir);
  }
  out.push_back(bundledPluginDir());
  return out;
}

std::string SolverRegistry::bundledPluginDir() {
  // Found from where this library is, not from where it was built or meant to be
  // installed: an install moved elsewhere, with the build tree gone, still finds its own.
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&SolverRegistry::bundledPluginDir), &info) || !info.dli_fname)
    return DWMPC_INSTALL_PLUGIN_DIR;
  std::error_code ec;
  const fs::path here = fs::weakly_canonical(info.dli_fname, ec).parent_path();
  if (!ec && here == fs::weakly_canonical(DWMPC_BUILD_CORE_DIR, ec)) return DWMPC_BUILD_PLUGIN_DIR;
  return (here / "dwmpc" / "plugins").string();  // an install: <libdir>/dwmpc/plugins
}

std::vector<BackendInfo> SolverRegistry::available() const {
  std::vector<BackendInfo> out;
  std::set<std::string> seen;
  for (const auto& dir : searchPath()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& p : files) {
      const std::string file = p.filename().string();
      if (file.rfind(kPrefix, 0) != 0 || p.extension() != ".so") continue;
      const std::string name = file.substr(kPrefix.size(), file.size() - kPrefix.size() - 3);
      if (seen.insert(name).second) out.push_back({name, p.string()});
    }
  }
  return out;
}

SolverHandle SolverRegistry::create(const std::string& name) const {
  const auto found = available();
  for (const auto& b : found)
    if (b.name == name) return load(b.path);
  std::string names, dirs;
  for (const auto& b : found) names += (names.empty() ? "" : ", ") + b.name;
  for (const auto& d : searchPath()) dirs += (dirs.empty() ? "" : ", ") + d;
  throw PluginError("unknown backend '" + name + "'; found: " + (names.empty() ? "none" : names) +
                    "; searched: " + (dirs.empty() ? "(empty search path)" : dirs) +
                    " (add directories with DWMPC_PLUGIN_PATH or plugin_path in the TOML)");
}

SolverHandle SolverRegistry::load(const std::string& path) const {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw PluginError(path + ": plugin file not found");
  // RTLD_NODELETE: a plugin and the libraries it brings stay mapped for the process's life.
  // Unmapping them is never safe: a plugin's CHOLMOD may bring the only libgomp of the
  // process, whose idle worker threads outlive the solver and fault once it is unmapped.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) throw PluginError(path + ": cannot load plugin: " + dlerror());
  std::shared_ptr<void> lib(handle, [](void* h) { dlclose(h); });
  const int abi = symbol<AbiFn>(handle, "dwmpc_plugin_abi_version", path)();
  if (abi != DWMPC_PLUGIN_ABI_VERSION)
    throw PluginError(path + ": plugin ABI version " + std::to_string(abi) + ", this dwmpc expects " +
                      std::to_string(DWMPC_PLUGIN_ABI_VERSION) + "; rebuild the plugin against this dwmpc");
  symbol<NameFn>(handle, "dwmpc_plugin_backend_name", path);
  const auto create = symbol<CreateFn>(handle, "dwmpc_plugin_create", path);
  const auto destroy = symbol<DestroyFn>(handle, "dwmpc_plugin_destroy", path);
  SubsystemSolver* inner = nullptr;
  try {
    inner = create();
  } catch (const std::exception& e) {
    throw PluginError(path + ": creating the solver failed: " + e.what());
  }
  if (!inner) throw PluginError(path + ": the plugin created no solver");
  auto* wrapper = new PluginSolver(inner, path);
  return SolverHandle(wrapper, [lib, destroy](SubsystemSolver* s) {
    auto* w = static_cast<PluginSolver*>(s);
    destroy(w->inner());
    delete w;
  });
}

}  // namespace dwmpc
