#include <cstdio>
#include <dwmpc/algorithms/crba.hpp>
#include <dwmpc/model/urdf_loader.hpp>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const dwmpc::RobotModel model = dwmpc::loadUrdf(argv[1]);
  dwmpc::RobotData data(model);
  const auto& M = dwmpc::crba(model, data, model.neutral());
  std::printf("consumer: nv = %d, M(0,0) = %.3f\n", model.nv, M(0, 0));
  return M(0, 0) > 0.0 ? 0 : 1;
}
