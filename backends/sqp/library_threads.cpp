#include "library_threads.hpp"

#include <dlfcn.h>

namespace dwmpc::sqp {

void limitLibraryThreads() {
  using SetInt = void (*)(int);
  if (auto set = reinterpret_cast<SetInt>(dlsym(RTLD_DEFAULT, "omp_set_dynamic"))) set(1);
  if (auto set = reinterpret_cast<SetInt>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
}

}  // namespace dwmpc::sqp
