#pragma once
// The simulator's MuJoCo state, shared with the off-screen renderer (same library).
#include <mujoco/mujoco.h>

#include <dwmpc/mujoco/simulator.hpp>
#include <vector>

namespace dwmpc {

struct Simulator::Impl {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<int> qmap, vmap, actuator, foot_geom;
  int trunk = -1, floor = -1;
  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

}  // namespace dwmpc
