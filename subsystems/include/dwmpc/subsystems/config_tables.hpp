#pragma once
// The split and scenario readers on a parsed document (e.g. built in memory from Python):
// the same checks and messages as loading the file, with `file` naming the document and
// the paths it gives relative to its folder. Needs toml++, which the other headers do not.
#include <dwmpc/config/toml_file.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <dwmpc/subsystems/split_config.hpp>
#include <string>

namespace dwmpc {

SplitConfig readSplitConfig(const toml::table& root, const std::string& file);
ScenarioConfig readScenarioConfig(const toml::table& root, const std::string& file);

}  // namespace dwmpc
