#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/config_tables.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <dwmpc/util/input_file.hpp>
#include <filesystem>

#include "consensus_table.hpp"

namespace dwmpc {

ScenarioConfig loadScenarioConfig(const std::string& path) {
  return readScenarioConfig(parseTomlFile(path), path);
}

ScenarioConfig readScenarioConfig(const toml::table& root, const std::string& path) {
  const TomlTable top(&root, path, "");
  top.allowOnly({"scenario", "low_level", "pushes", "consensus"});
  ScenarioConfig c;
  c.file = path;
  auto resolve = [&](const std::string& p) { return pathBeside(path, p); };
  const TomlTable s = top.table("scenario");
  s.allowOnly(
      {"problem", "split", "mjcf", "duration", "mpc_rate", "startup_iterations", "iterations_per_tick"});
  c.problem = resolve(s.requiredString("problem"));
  c.split = resolve(s.requiredString("split"));
  c.mjcf = resolve(s.requiredString("mjcf"));
  for (const auto& [key, file] : {std::pair<const char*, const std::string*>{"problem", &c.problem},
                                  {"split", &c.split},
                                  {"mjcf", &c.mjcf}})
    if (const std::string problem =
            inputFileProblem(*file, key == std::string("mjcf") ? "MuJoCo XML" : "TOML", 64u << 20);
        !problem.empty())
      throw ConfigError(s.where(key) + ": " + problem);
  c.iterations_per_tick = static_cast<int>(s.integer("iterations_per_tick", 1, 1, 1000));
  c.duration = s.number("duration", c.duration, kMinScenarioDuration, kMaxScenarioDuration);
  c.mpc_rate = s.number("mpc_rate", c.mpc_rate, 1.0, 1e4);
  c.startup_iterations = static_cast<int>(s.integer("startup_iterations", c.startup_iterations, 1, 10000));
  const TomlTable ll = top.table("low_level");
  ll.allowOnly({"bandwidth", "damping_ratio", "kp", "kd", "reference"});
  if (ll.has("reference")) {
    const std::string r = ll.string("reference", "interpolated");
    if (r != "interpolated" && r != "next_node")
      throw ConfigError(ll.where("reference") + ": \"" + r +
                        "\": expected \"interpolated\" or \"next_node\"");
    c.low_level.reference = r == "next_node" ? JointReference::NextNode : JointReference::Interpolated;
  }
  c.low_level.bandwidth_hz = ll.number("bandwidth", c.low_level.bandwidth_hz, 0.01, 1e4);
  c.low_level.damping_ratio = ll.number("damping_ratio", c.low_level.damping_ratio, 0.0, 100.0);
  constexpr double kMaxGain = 1e6;
  c.low_level.kp = readJointOverrides(ll, "kp", 0.0, kMaxGain);
  c.low_level.kd = readJointOverrides(ll, "kd", 0.0, kMaxGain);
  const TomlTable p = top.table("pushes");
  p.allowOnly({"max_velocity_change", "max_force", "duration", "interval", "start"});
  if (p.has("max_velocity_change") && p.has("max_force"))
    throw ConfigError(
        p.where("max_force") +
        ": give pushes either as a velocity change (max_velocity_change) or as a force, not both");
  c.pushes.max_force = p.number("max_force", c.pushes.max_force, 0.0, 1e6);
  if (p.has("max_force")) c.pushes.max_velocity_change = 0.0;
  c.pushes.max_velocity_change = p.number("max_velocity_change", c.pushes.max_velocity_change, 0.0, 100.0);
  c.pushes.duration = p.number("duration", c.pushes.duration, 0.0, kMaxScenarioDuration);
  c.pushes.interval = p.number("interval", c.pushes.interval, kMinPushInterval, kMaxScenarioDuration);
  c.pushes.start = p.number("start", c.pushes.start, 0.0, kMaxScenarioDuration);
  if (c.pushes.duration > c.pushes.interval)
    throw ConfigError(p.where("duration") + ": a push lasts longer than the interval between pushes");
  c.consensus = readConsensusTable(top.table("consensus"));
  return c;
}

}  // namespace dwmpc
