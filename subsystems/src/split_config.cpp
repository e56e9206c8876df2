#include <algorithm>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/config_tables.hpp>
#include <dwmpc/subsystems/split_config.hpp>
#include <dwmpc/util/strings.hpp>
#include <map>

#include "consensus_table.hpp"

namespace dwmpc {

namespace {
const std::string kPrefixMarker = "\x01prefix:";  // joint_prefixes entries until resolved
}

ConsensusOverrides readConsensusTable(const TomlTable& c) {
  c.allowOnly({"rho", "rho_linear", "rho_angular", "sigma", "tolerance", "local_violation_tolerance",
               "max_iterations", "inner_iterations", "local", "parallel", "threads", "pin_threads",
               "share_contact_forces", "rho_force", "share_costs", "force_tolerance",
               "exchange_sensitivities", "sensitivity_relaxation", "shifted_dual_scale"});
  ConsensusOverrides o;
  auto number = [&](const char* key, std::optional<double>& to, double min, double max = 1e300) {
    if (c.has(key)) to = c.number(key, 0.0, min, max);
  };
  auto flag = [&](const char* key, std::optional<bool>& to) {
    if (c.has(key)) to = c.boolean(key, false);
  };
  auto count = [&](const char* key, std::optional<int>& to, long min, long max) {
    if (c.has(key)) to = static_cast<int>(c.integer(key, min, min, max));
  };
  number("rho", o.rho_linear, 0.0);  // both entries, unless given apart
  o.rho_angular = o.rho_linear;
  number("rho_linear", o.rho_linear, 0.0);
  number("rho_angular", o.rho_angular, 0.0);
  number("sigma", o.sigma, 0.0);
  flag("share_contact_forces", o.share_contact_forces);
  number("rho_force", o.rho_force, 0.0);
  flag("share_costs", o.share_costs);
  number("force_tolerance", o.force_tolerance, 0.0);
  number("tolerance", o.tolerance, 0.0);
  number("local_violation_tolerance", o.local_violation_tolerance, 0.0);
  count("max_iterations", o.max_iterations, 1, 100000);
  count("inner_iterations", o.inner_iterations, 1, 1000);
  if (c.has("local")) {
    const std::string local = c.string("local", "");
    if (local != "newton_step" && local != "solve")
      throw ConfigError(c.where("local") +
                        ": expected \"newton_step\" (one Newton step per iteration, the "
                        "paper's scheme) or \"solve\" (solve each local problem), got \"" +
                        local + "\"");
    o.local_solve = local == "solve";
  }
  flag("parallel", o.parallel);
  count("threads", o.threads, 0, 1024);
  flag("pin_threads", o.pin_threads);
  flag("exchange_sensitivities", o.exchange_sensitivities);
  number("sensitivity_relaxation", o.sensitivity_relaxation, 1e-6, 1.0);
  number("shifted_dual_scale", o.shifted_dual_scale, 0.0, 1.0);
  return o;
}

void ConsensusOverrides::applyTo(ConsensusSettings& s) const {
  auto set = [](auto& to, const auto& from) {
    if (from) to = *from;
  };
  set(s.rho_linear, rho_linear);
  set(s.rho_angular, rho_angular);
  set(s.sigma, sigma);
  set(s.rho_force, rho_force);
  set(s.tolerance, tolerance);
  set(s.force_tolerance, force_tolerance);
  set(s.local_violation_tolerance, local_violation_tolerance);
  set(s.sensitivity_relaxation, sensitivity_relaxation);
  set(s.shifted_dual_scale, shifted_dual_scale);
  set(s.share_contact_forces, share_contact_forces);
  set(s.share_costs, share_costs);
  set(s.local_solve, local_solve);
  set(s.parallel, parallel);
  set(s.pin_threads, pin_threads);
  set(s.exchange_sensitivities, exchange_sensitivities);
  set(s.max_iterations, max_iterations);
  set(s.inner_iterations, inner_iterations);
  set(s.threads, threads);
}

SplitConfig loadSplitConfig(const std::string& path) { return readSplitConfig(parseTomlFile(path), path); }

SplitConfig readSplitConfig(const toml::table& root, const std::string& path) {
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
  readConsensusTable(top.table("consensus")).applyTo(split.consensus);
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
    // A flat foot's name stands for its sole's corners ("<foot>:front_left", ...).
    std::vector<std::string> points;
    for (const auto& c : s.contacts) {
      const std::size_t before = points.size();
      if (std::find(contact_frames.begin(), contact_frames.end(), c) == contact_frames.end())
        for (const auto& f : contact_frames)
          if (f.rfind(c + ":", 0) == 0) points.push_back(f);
      if (points.size() == before) points.push_back(c);  // a point, or an error below that names it
    }
    s.contacts = points;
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
