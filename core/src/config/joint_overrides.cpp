#include <dwmpc/config/joint_overrides.hpp>
#include <dwmpc/util/strings.hpp>

namespace dwmpc {

std::vector<JointOverride> readJointOverrides(const TomlTable& table, const std::string& key, double min,
                                              double max) {
  if (!table.has(key)) return {};
  if (!table.isTable(key)) return {{"", table.number(key, 0.0, min, max), table.where(key)}};
  const TomlTable t = table.table(key);
  std::vector<JointOverride> out;
  for (const std::string& prefix : t.keys())
    out.push_back({prefix, t.number(prefix, 0.0, min, max), t.where(prefix)});
  return out;
}

void applyJointOverrides(const RobotModel& model, const std::vector<JointOverride>& overrides, VecX& values,
                         std::vector<bool>* set) {
  const std::vector<std::string> names = model.jointNames();
  std::vector<std::string> prefixes;
  for (const auto& o : overrides) {
    bool matched = false;
    for (const auto& n : names) matched |= n.compare(0, o.prefix.size(), o.prefix) == 0;
    if (!matched)
      throw ConfigError(o.where + ": no joint of " + model.source +
                        " is named so or starts so (closest: " + closestNames(o.prefix, names) + ")");
    prefixes.push_back(o.prefix);
  }
  for (int j = 0; j < model.nj; ++j)
    if (const int o = longestPrefixMatch(prefixes, names[static_cast<std::size_t>(j)]); o >= 0) {
      values[j] = overrides[static_cast<std::size_t>(o)].value;
      if (set) (*set)[static_cast<std::size_t>(j)] = true;
    }
}

}  // namespace dwmpc
