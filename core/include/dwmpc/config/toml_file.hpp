#pragma once
// What every configuration loader does first: parse its file (errors name the file, line
// and column) and resolve the paths it names relative to it. For the readers in core and
// in the layers above it (subsystems/); it needs toml++, which the other public headers
// do not.
#include <toml++/toml.h>

#include <string>

namespace dwmpc {

/// Throws ConfigError "file:line:column: what" for a syntax error, "file: what" otherwise.
toml::table parseTomlFile(const std::string& path);

/// `relative` resolved against the folder of `file`, normalised.
std::string pathBeside(const std::string& file, const std::string& relative);

struct ProblemConfig;
/// loadProblemConfig of a parsed document (e.g. built in memory): `file` names it in the
/// messages, and the paths it gives are relative to its folder.
ProblemConfig readProblemConfig(const toml::table& root, const std::string& file);

}  // namespace dwmpc
