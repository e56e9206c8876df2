// libFuzzer harness: the split file reader and its resolution against the shipped
// quadruped with arm. Any input must be accepted or refused with a ConfigError.
#include <spdlog/spdlog.h>

#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <dwmpc/subsystems/split_config.hpp>

#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  spdlog::set_level(spdlog::level::off);
  static const dwmpc::RobotModel model = dwmpc::loadUrdf(DWMPC_CONFIG_DIR "/robots/quadruped_arm.urdf");
  static const std::vector<std::string> contacts{"FL_foot", "FR_foot", "RL_foot", "RR_foot"};
  const dwmpc::fuzz::InputFile file(data, size, ".split.toml");
  try {
    dwmpc::SplitConfig split = dwmpc::loadSplitConfig(file.path());
    dwmpc::resolveSplit(split, model, contacts);
  } catch (const dwmpc::ConfigError&) {
  }
  return 0;
}
