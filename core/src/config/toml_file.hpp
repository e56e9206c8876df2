#pragma once
// What every configuration loader does first: parse its file (errors name the file, line
// and column) and resolve the paths it names relative to it. Private to core/src/config:
// the public headers do not need toml++.
#include <toml++/toml.h>

#include <string>

namespace dwmpc {

/// Throws ConfigError "file:line:column: what" for a syntax error, "file: what" otherwise.
toml::table parseTomlFile(const std::string& path);

/// `relative` resolved against the folder of `file`, normalised.
std::string pathBeside(const std::string& file, const std::string& relative);

}  // namespace dwmpc
