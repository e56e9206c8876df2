// libFuzzer harness: the scenario file reader, with its consensus overrides applied.
// Any input must be accepted or refused with a ConfigError.
#include <spdlog/spdlog.h>

#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>

#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  spdlog::set_level(spdlog::level::off);
  const dwmpc::fuzz::InputFile file(data, size, ".scenario.toml");
  try {
    const dwmpc::ScenarioConfig scenario = dwmpc::loadScenarioConfig(file.path());
    dwmpc::ConsensusSettings settings;
    scenario.consensus.applyTo(settings);
  } catch (const dwmpc::ConfigError&) {
  }
  return 0;
}
