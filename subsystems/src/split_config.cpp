#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_file.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/split_config.hpp>
#include <dwmpc/util/strings.hpp>
#include <map>

#include "consensus_table.hpp"

namespace dwmpc {

namespace {
const std::string kPrefixMarker = "\x01prefix:";  // joint_prefixes entries until resolved
}

void readConsensusTable(const TomlTable& c, ConsensusSettings& cs) {
  c.allowOnly({"rho", "rho_linear", "rho_angular", "sigma", "tolerance", "local_violation_tolerance",
               "max_iterations", "inner_iterations", "local", "parallel", "threads", "pin_threads",
               "share_contact_forces", "rho_force", "share_costs", "force_tolerance",
               "exchange_sensitivities", "sensitivity_relaxation", "shifted_dual_scale"});
  const double rho = c.number("rho", cs.rho_linear, 0.0);
  cs.rho_linear = c.number("rho_linear", rho, 0.0);
  cs.rho_angular = c.number("rho_angular", rho, 0.0);
  cs.sigma = c.number("sigma", cs.sigma, 0.0);
  cs.share_contact_forces = c.boolean("share_contact_forces", cs.share_contact_forces);
  cs.rho_force = c.number("rho_force", cs.rho_force, 0.0);
  cs.share_costs = c.boolean("share_costs", cs.share_costs);
  cs.force_tolerance = c.number("force_tolerance", cs.force_tolerance, 0.0);
  cs.tolerance = c.number("tolerance", cs.tolerance, 0.0);
  cs.local_violation_tolerance = c.number("local_violation_tolerance", cs.local_violation_tolerance, 0.0);
  cs.max_iterations = static_cast<int>(c.integer("max_iterations", cs.max_iterations, 1, 100000));
  cs.inner_iterations = static_cast<int>(c.integer("inner_iterations", cs.inner_iterations, 1, 1000));
  const std::string local = c.string("local", cs.local_solve ? "solve" : "newton_step");
  if (local != "newton_step" && local != "solve")
    throw ConfigError(c.where("local") +
                      ": expected \"newton_step\" (one Newton step per iteration, the "
                      "paper's scheme) or \"solve\" (solve each local problem), got \"" +
                      local + "\"");
  cs.local_solve = local == "solve";
  cs.parallel = c.boolean("parallel", cs.parallel);
  cs.threads = static_cast<int>(c.integer("threads", cs.threads, 0, 1024));
  cs.pin_threads = c.boolean("pin_threads", cs.pin_threads);
  cs.exchange_sensitivities = c.boolean("exchange_sensitivities", cs.exchange_sensitivities);
  cs.sensitivity_relaxation = c.number("sensitivity_relaxation", cs.sensitivity_relaxation, 1e-6, 1.0);
  cs.shifted_dual_scale = c.number("shifted_dual_scale", cs.shifted_dual_scale, 0.0, 1.0);
}

SplitConfig loadSplitConfig(const std::string& path) {
  const toml::table root = parseTomlFile(path);
  const TomlTable top(&root, path, "");
  top.allowOnly({"subsystems", "consensus"});
  const toml::table* subs = root["subsystems"].as_table();
  if (!subs || subs->empty())
    throw ConfigError(path + ": subsystems: expected at least one [subsystems.NAME] table");
  SplitConfig split;
  split.file = path;
  const TomlTable subsystems = top.table("subsystems");
  for (const auto& [k, v] : *subs) {
    const std::string name(k.str());
    const TomlTable t = subsystems.table(name);
    t.allowOnly({"joints", "joint_prefixes", "contacts", "backend", "options", "owns_base"});
    SubsystemSpec s;
    s.name = name;
    if (t.has("joints")) s.joints = t.strings("joints");
    if (t.has("joint_prefixes"))
      for (const auto& p : t.strings("joint_prefixes")) s.joints.push_back(kPrefixMarker + p);
    if (t.has("contacts") && static_cast<const toml::table*>(t.raw())->get("contacts")->is_string()) {
      if (t.string("contacts", "") != "all")
        throw ConfigError(t.where("contacts") +
                          ": expected a list of contact frames or \"all\" (every contact of "
                          "the problem), got \"" +
                          t.string("contacts", "") + "\"");
      s.all_contacts = true;
    } else if (t.has("contacts")) {
      s.contacts = t.strings("contacts");
    }
    s.backend = t.string("backend", "sqp");
    s.owns_base = t.boolean("owns_base", true);
    s.options = solverOptionsFrom(t.table("options"));
    split.subsystems.push_back(std::move(s));
  }
  bool any_base = false;
  for (const auto& s : split.subsystems) any_base = any_base || s.owns_base;
  if (!any_base)
    throw ConfigError(path + ": no subsystem has owns_base = true; one must carry the floating base");
  readConsensusTable(top.table("consensus"), split.consensus);
  return split;
}

void resolveSplit(SplitConfig& split, const RobotModel& model,
                  const std::vector<std::string>& contact_frames) {
  const std::vector<std::string> joint_names = model.jointNames();
  std::map<int, std::string> joint_owner, contact_owner;
  for (auto& s : split.subsystems) {
    const std::string where = split.file + ": subsystems." + s.name;
    s.joint_indices.clear();
    s.contact_indices.clear();
    if (s.all_contacts) s.contacts = contact_frames;
    std::vector<std::string> expanded;
    for (const auto& j : s.joints) {
      if (j.rfind(kPrefixMarker, 0) == 0) {
        const std::string prefix = j.substr(kPrefixMarker.size());
        const auto found = model.jointsWithPrefix({prefix});
        if (found.empty())
          throw ConfigError(where + ".joint_prefixes: no joint starts with '" + prefix +
                            "' (joints: " + closestNames(prefix, joint_names, 4) + ", ...)");
        for (int idx : found) expanded.push_back(joint_names[idx]);
      } else {
        expanded.push_back(j);
      }
    }
    s.joints = expanded;
    if (s.joints.empty() && s.contacts.empty())
      throw ConfigError(where + ": no joints and no contacts (expected joints, joint_prefixes or contacts)");
    for (const auto& j : s.joints) {
      int idx = -1;
      for (int i = 0; i < model.nj; ++i)
        if (joint_names[i] == j) idx = i;
      if (idx < 0)
        throw ConfigError(where + ".joints: no moving joint '" + j + "' in " + model.source +
                          " (closest: " + closestNames(j, joint_names) + ")");
      if (auto it = joint_owner.find(idx); it != joint_owner.end())
        throw ConfigError(where + ".joints: '" + j + "' is already in subsystem '" + it->second +
                          "'; every joint belongs to exactly one subsystem");
      joint_owner[idx] = s.name;
      s.joint_indices.push_back(idx);
    }
    for (const auto& c : s.contacts) {
      int idx = -1;
      for (std::size_t i = 0; i < contact_frames.size(); ++i)
        if (contact_frames[i] == c) idx = static_cast<int>(i);
      if (idx < 0)
        throw ConfigError(where + ".contacts: '" + c + "' is not a contact frame of the problem (closest: " +
                          closestNames(c, contact_frames) + ")");
      if (auto it = contact_owner.find(idx); it != contact_owner.end())
        throw ConfigError(where + ".contacts: '" + c + "' is already in subsystem '" + it->second + "'");
      contact_owner[idx] = s.name;
      s.contact_indices.push_back(idx);
    }
  }
  for (int i = 0; i < model.nj; ++i)
    if (!joint_owner.count(i))
      throw ConfigError(split.file + ": joint '" + joint_names[i] + "' is in no subsystem; every joint of " +
                        model.source + " belongs to exactly one");
  for (std::size_t i = 0; i < contact_frames.size(); ++i)
    if (!contact_owner.count(static_cast<int>(i)))
      throw ConfigError(split.file + ": contact '" + contact_frames[i] + "' is in no subsystem");
}

}  // namespace dwmpc
