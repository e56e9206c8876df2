// libFuzzer harness: the URDF loader and the MJCF writer on arbitrary bytes. Any input must
// load or end in a ModelError; a crash, a hang or another exception is a finding.
#include <spdlog/spdlog.h>

#include <cstdint>
#include <dwmpc/model/mjcf_writer.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  spdlog::set_level(spdlog::level::off);
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const dwmpc::RobotModel model = dwmpc::loadUrdfString(xml, "fuzz.urdf");
    dwmpc::MjcfOptions options;
    (void)dwmpc::mjcfFromUrdfString(xml, "fuzz.urdf", options);
  } catch (const dwmpc::ModelError&) {
  }
  return 0;
}
