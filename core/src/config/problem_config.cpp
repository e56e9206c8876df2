#include <algorithm>
#include <cmath>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_file.hpp>
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/util/strings.hpp>
#include <filesystem>
#include <limits>

namespace dwmpc {

namespace {

namespace fs = std::filesystem;

/// How far above the ground a contact frame may be at the nominal posture (feet of uneven
/// legs); beyond, it is no foot and the solver cannot place it.
constexpr double kContactReach = 0.05;

}  // namespace

SolverOptions solverOptionsFrom(const TomlTable& t) {
  SolverOptions out;
  const auto* table = static_cast<const toml::table*>(t.raw());
  if (!table) return out;
  for (const auto& [k, v] : *table) {
    const std::string key(k.str());
    if (auto b = v.value_exact<bool>())
      out[key] = *b;
    else if (auto i = v.value_exact<int64_t>()) {
      // Backends read counts as int: a wider value would be truncated, not refused.
      if (*i < std::numeric_limits<int>::min() || *i > std::numeric_limits<int>::max())
        throw ConfigError(t.where(key) + ": " + std::to_string(*i) +
                          " is out of range (expected an integer in [" +
                          std::to_string(std::numeric_limits<int>::min()) + ", " +
                          std::to_string(std::numeric_limits<int>::max()) + "])");
      out[key] = static_cast<long>(*i);
    } else if (auto d = v.value_exact<double>()) {
      if (!std::isfinite(*d))
        throw ConfigError(t.where(key) + ": expected a finite number, got " + std::to_string(*d));
      out[key] = *d;
    } else if (auto s = v.value_exact<std::string>())
      out[key] = *s;
    else
      throw ConfigError(t.where(key) + ": expected a boolean, number or string");
  }
  return out;
}

namespace {

Vec3 weight3(const TomlTable& t, const std::string& key, const Vec3& fallback) {
  const Vec3 v = t.vec3(key, fallback, 0.0, 1e12);
  return v;
}

/// [robot.soles]: the feet that are flat, each a rectangle in its foot frame.
void readSoles(const TomlTable& robot, ProblemConfig& c) {
  const TomlTable soles = robot.table("soles");
  for (const std::string& foot : soles.keys()) {
    if (std::find(c.feet.begin(), c.feet.end(), foot) == c.feet.end())
      throw ConfigError(soles.where(foot) + ": '" + foot +
                        "' is not one of robot.contacts (closest: " + closestNames(foot, c.feet) + ")");
    if (!soles.isTable(foot))
      throw ConfigError(soles.where(foot) +
                        ": expected a table { length = ..., width = ..., centre = [x, y, z] }");
    const TomlTable t = soles.table(foot);
    t.allowOnly({"length", "width", "centre"});
    FootSole sole;
    // Above 2 m no foot: a typo in the units.
    sole.length = t.number("length", 0.0, 1e-3, 2.0);
    sole.width = t.number("width", 0.0, 1e-3, 2.0);
    if (!t.has("length") || !t.has("width"))
      throw ConfigError(t.where(t.has("length") ? "width" : "length") +
                        ": missing: the sole's size along the foot frame's x and y axes [m]");
    sole.centre = t.vec3("centre", Vec3::Zero(), -10.0, 10.0);
    c.soles[foot] = sole;
  }
  c.contacts.clear();
  c.contact_foot.clear();
  for (std::size_t f = 0; f < c.feet.size(); ++f) {
    const auto sole = c.soles.find(c.feet[f]);
    const std::vector<std::string> points =
        sole == c.soles.end() ? std::vector<std::string>{c.feet[f]} : soleCornerNames(c.feet[f]);
    for (const auto& name : points) {
      c.contacts.push_back(name);
      c.contact_foot.push_back(static_cast<int>(f));
    }
  }
}

/// Values given per foot (gait offsets), held per contact point.
std::vector<double> perContact(const ProblemConfig& c, const std::vector<double>& per_foot) {
  std::vector<double> out;
  for (int f : c.contact_foot) out.push_back(per_foot[static_cast<std::size_t>(f)]);
  return out;
}

/// The robot: its URDF, contact frames, nominal posture and ground height.
void readRobot(const TomlTable& top, const std::string& file, ProblemConfig& c) {
  const TomlTable robot = top.table("robot");
  robot.allowOnly({"urdf", "contacts", "soles", "nominal_joints", "ground_height"});
  c.urdf = pathBeside(file, robot.requiredString("urdf"));
  c.feet = robot.strings("contacts");
  if (c.feet.empty()) throw ConfigError(robot.where("contacts") + ": expected at least one contact frame");
  for (std::size_t i = 0; i < c.feet.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (c.feet[i] == c.feet[k])
        throw ConfigError(robot.where("contacts") + ": '" + c.feet[i] + "' is listed twice");
  readSoles(robot, c);
  c.nominal_joints.where = robot.where("nominal_joints");
  if (robot.isTable("nominal_joints")) {
    const TomlTable named = robot.table("nominal_joints");
    for (const std::string& key : named.keys())
      c.nominal_joints.named.emplace_back(key, named.number(key, 0.0, -1e3, 1e3));
    if (c.nominal_joints.named.empty())
      throw ConfigError(c.nominal_joints.where + ": expected a value for every joint, got an empty table");
  } else {
    c.nominal_joints.ordered = robot.numbers("nominal_joints", 0, -1e3, 1e3);
  }
  c.ground_height = robot.number("ground_height", 0.0, -100.0, 100.0);
}

/// The horizon: its node count and intervals.
void readHorizon(const TomlTable& top, ProblemConfig& c) {
  const TomlTable horizon = top.table("horizon");
  horizon.allowOnly({"nodes", "dt"});
  // A thousand nodes is ten seconds at 0.01 s: far beyond any MPC horizon, and bounds memory.
  const long nodes = horizon.integer("nodes", 0, 1, 1000);
  if (nodes == 0) throw ConfigError(horizon.where("nodes") + ": missing (expected an integer >= 1)");
  const auto* ht = static_cast<const toml::table*>(horizon.raw());
  // An interval beyond a second is no MPC step: the Euler dynamics and the gait need small ones.
  if (ht && (*ht)["dt"].is_array()) {
    c.dt = horizon.numbers("dt", static_cast<std::size_t>(nodes), 1e-6, 1.0);
  } else {
    c.dt.assign(nodes, horizon.number("dt", 0.01, 1e-6, 1.0));
  }
}

/// The gait before any stand-up.
void readGait(const TomlTable& top, ProblemConfig& c) {
  const TomlTable gait = top.table("gait");
  gait.allowOnly({"duty_factor", "step_frequency", "step_height", "phase_offsets"});
  c.gait.duty_factor = gait.number("duty_factor", 0.65, 0.0, 1.0);
  c.gait.step_frequency = gait.number("step_frequency", 1.35, 0.0, 20.0);
  c.gait.step_height = gait.number("step_height", 0.10, 0.0, 1.0);
  if (gait.has("phase_offsets"))
    c.gait.phase_offsets = perContact(c, gait.numbers("phase_offsets", c.feet.size(), -1e3, 1e3));
}

/// The stand-up, when the table is there.
void readStandUp(const TomlTable& top, ProblemConfig& c) {
  const TomlTable up = top.table("stand_up");
  up.allowOnly({"start", "pitch", "rise_time", "lifted", "lift_off", "walk_start", "walk_duty_factor",
                "walk_step_frequency", "walk_step_height", "walk_phase_offsets", "upright_joints",
                "upright_base_height"});
  if (up.raw()) {
    StandUpSettings& su = c.gait.stand_up;
    su.enabled = true;
    su.start = up.number("start", su.start, 0.0, 1e4);
    su.pitch = up.number("pitch", su.pitch, -M_PI, M_PI);
    su.rise_time = up.number("rise_time", su.rise_time, 0.0, 1e3);
    su.lift_off = up.number("lift_off", su.start, su.start, 1e4);
    for (const auto& name : up.strings("lifted")) {
      const auto it = std::find(c.feet.begin(), c.feet.end(), name);
      if (it == c.feet.end())
        throw ConfigError(up.where("lifted") + ": '" + name +
                          "' is not one of robot.contacts (closest: " + closestNames(name, c.feet) + ")");
      for (std::size_t k = 0; k < c.contacts.size(); ++k)
        if (c.contact_foot[k] == it - c.feet.begin()) su.lifted.push_back(static_cast<int>(k));
    }
    if (su.lifted.size() >= c.contacts.size())
      throw ConfigError(up.where("lifted") + ": at least one contact must stay on the ground");
    su.walk_start = up.number("walk_start", std::max(su.walk_start, su.start), su.start, 1e4);
    su.walk_duty_factor = up.number("walk_duty_factor", su.walk_duty_factor, 0.0, 1.0);
    su.walk_step_frequency = up.number("walk_step_frequency", su.walk_step_frequency, 0.0, 20.0);
    su.walk_step_height = up.number("walk_step_height", su.walk_step_height, 0.0, 1.0);
    if (up.has("walk_phase_offsets"))
      su.walk_phase_offsets = perContact(c, up.numbers("walk_phase_offsets", c.feet.size(), -1e3, 1e3));
    if (up.has("upright_joints")) {
      const std::vector<double> j = up.numbers("upright_joints", 0, -1e3, 1e3);
      su.upright_joints = Eigen::Map<const VecX>(j.data(), static_cast<Eigen::Index>(j.size()));
    }
    su.upright_base_height = up.number("upright_base_height", 0.0, 0.0, 10.0);
  }
}

/// The motion command.
void readCommand(const TomlTable& top, ProblemConfig& c) {
  const TomlTable cmd = top.table("command");
  cmd.allowOnly({"base_velocity", "yaw_rate", "base_height", "ramp_time"});
  c.command.ramp_time = cmd.number("ramp_time", 0.0, 0.0, 1e3);
  c.command.base_velocity = cmd.vec3("base_velocity", Vec3::Zero(), -20.0, 20.0);
  c.command.yaw_rate = cmd.number("yaw_rate", 0.0, -10.0, 10.0);
  c.base_height_given = cmd.has("base_height");
  c.command.base_height = cmd.number("base_height", 0.0, 0.0, 10.0);
}

/// The cost weights.
void readWeights(const TomlTable& top, ProblemConfig& c) {
  const TomlTable w = top.table("weights");
  w.allowOnly({"base_position", "base_orientation", "base_linear_velocity", "base_angular_velocity",
               "joint_position", "joint_velocity", "torque", "contact_force", "foot_position",
               "terminal_scale", "joint_position_by_prefix", "stance_foot_velocity"});
  OcpWeights& W = c.weights;
  const TomlTable by_prefix = w.table("joint_position_by_prefix");
  if (const auto* t = static_cast<const toml::table*>(by_prefix.raw()))
    for (const auto& [k, v] : *t)
      c.joint_position_by_prefix[std::string(k.str())] = by_prefix.number(std::string(k.str()), 0.0, 0.0);
  W.base_position = weight3(w, "base_position", W.base_position);
  W.base_orientation = weight3(w, "base_orientation", W.base_orientation);
  W.base_linear_velocity = weight3(w, "base_linear_velocity", W.base_linear_velocity);
  W.base_angular_velocity = weight3(w, "base_angular_velocity", W.base_angular_velocity);
  W.joint_position = w.number("joint_position", W.joint_position, 0.0);
  W.joint_velocity = w.number("joint_velocity", W.joint_velocity, 0.0);
  W.torque = w.number("torque", W.torque, 0.0);
  W.contact_force = w.number("contact_force", W.contact_force, 0.0);
  W.foot_position = weight3(w, "foot_position", W.foot_position);
  W.terminal_scale = w.number("terminal_scale", W.terminal_scale, 0.0);
  W.stance_foot_velocity = w.number("stance_foot_velocity", W.stance_foot_velocity, 0.0);
}

/// The end effector and its path, when a frame is named.
void readEndEffector(const TomlTable& top, ProblemConfig& c) {
  OcpWeights& W = c.weights;
  const TomlTable ee = top.table("end_effector");
  ee.allowOnly({"frame", "weight", "path", "size", "period", "pitch", "axis"});
  if (ee.has("frame")) {
    c.end_effector_frame = ee.requiredString("frame");
    W.end_effector_position = weight3(ee, "weight", W.end_effector_position);
    const std::string path = ee.string("path", "triangular_spiral");
    if (path != "triangular_spiral")
      throw ConfigError(ee.where("path") + ": expected \"triangular_spiral\", got \"" + path + "\"");
    TriangularSpiral& s = c.end_effector_path;
    s.size = ee.number("size", s.size, 0.0, 10.0);
    s.period = ee.number("period", s.period, 1e-3, 1e4);
    // By default the spiral advances with the commanded velocity: the robot keeps up.
    s.axis = ee.vec3("axis", Vec3::UnitX(), -1e3, 1e3);
    if (s.axis.norm() < 1e-9) throw ConfigError(ee.where("axis") + ": expected a non-zero direction");
    s.pitch = ee.number("pitch", c.command.base_velocity.dot(s.axis.normalized()) * s.period, -100.0, 100.0);
  } else if (ee.has("weight") || ee.has("path") || ee.has("size") || ee.has("period") || ee.has("pitch") ||
             ee.has("axis")) {
    throw ConfigError(ee.where("frame") + ": missing: the end effector's frame (a URDF link)");
  }
}

/// The limits: friction, forces, slip, torques and velocities.
void readLimits(const TomlTable& top, ProblemConfig& c) {
  const TomlTable lim = top.table("limits");
  lim.allowOnly({"friction", "max_normal_force", "slip_tolerance", "torque", "velocity"});
  c.torque_limits = readJointOverrides(lim, "torque", 1e-6, 1e6);      // [Nm]
  c.velocity_limits = readJointOverrides(lim, "velocity", 1e-6, 1e4);  // [rad/s]
  c.limits.friction = lim.number("friction", c.limits.friction, 1e-6, 10.0);
  c.limits.max_normal_force = lim.number("max_normal_force", c.limits.max_normal_force, 1e-6);
  c.limits.slip_tolerance = lim.number("slip_tolerance", c.limits.slip_tolerance, 1e-9);
}

/// The backend and its options.
void readSolver(const TomlTable& top, const std::string& file, ProblemConfig& c) {
  const TomlTable solver = top.table("solver");
  solver.allowOnly({"backend", "plugin_path", "options"});
  c.backend = solver.string("backend", "sqp");
  if (solver.has("plugin_path"))
    for (const auto& p : solver.strings("plugin_path")) c.plugin_path.push_back(pathBeside(file, p));
  c.solver_options = solverOptionsFrom(solver.table("options"));
}

}  // namespace

ProblemConfig loadProblemConfig(const std::string& path) {
  return readProblemConfig(parseTomlFile(path), path);
}

ProblemConfig readProblemConfig(const toml::table& root, const std::string& path) {
  const TomlTable top(&root, path, "");
  top.allowOnly(
      {"robot", "horizon", "gait", "command", "weights", "limits", "solver", "end_effector", "stand_up"});
  ProblemConfig c;
  c.file = path;
  readRobot(top, path, c);
  readHorizon(top, c);
  readGait(top, c);
  readStandUp(top, c);
  readCommand(top, c);
  readWeights(top, c);
  readEndEffector(top, c);
  readLimits(top, c);
  readSolver(top, path, c);
  return c;
}

namespace {

/// The posture's value for every joint of the model: a list in the model's joint order, or
/// a table by name or longest prefix that leaves no joint out and names only joints.
VecX resolvePosture(const JointPosture& posture, const RobotModel& model, const std::string& urdf) {
  const std::vector<std::string> names = model.jointNames();
  if (posture.named.empty()) {
    if (static_cast<int>(posture.ordered.size()) != model.nj) {
      std::string order;
      for (std::size_t j = 0; j < names.size() && j < 40; ++j) order += (j ? ", " : "") + names[j];
      throw ConfigError(posture.where + ": expected " + std::to_string(model.nj) + " values (the joints of " +
                        urdf + ", in this order: " + order + "), got " +
                        std::to_string(posture.ordered.size()) + "; or a table by joint name, e.g. { " +
                        (names.empty() ? "" : names[0]) + " = 0.0, ... }");
    }
    return Eigen::Map<const VecX>(posture.ordered.data(), model.nj);
  }
  std::vector<JointOverride> overrides;
  for (const auto& [key, value] : posture.named) overrides.push_back({key, value, posture.where + "." + key});
  VecX values(model.nj);
  std::vector<bool> given(static_cast<std::size_t>(model.nj), false);
  applyJointOverrides(model, overrides, values, &given);
  std::string missing;
  for (int j = 0; j < model.nj; ++j)
    if (!given[static_cast<std::size_t>(j)])
      missing += (missing.empty() ? "" : ", ") + names[static_cast<std::size_t>(j)];
  if (!missing.empty())
    throw ConfigError(posture.where + ": no value for joint(s) " + missing + " of " + urdf);
  return values;
}

}  // namespace

namespace {

/// [limits] torque / velocity over the URDF's.
void applyLimitOverrides(const ProblemConfig& c, RobotModel& m) {
  VecX effort = m.effortLimits(), velocity = m.velocityLimits();
  applyJointOverrides(m, c.torque_limits, effort);
  applyJointOverrides(m, c.velocity_limits, velocity);
  for (int j = 0; j < m.nj; ++j) {
    m.bodies[j + 1].effort = effort[j];
    m.bodies[j + 1].velocity = velocity[j];
  }
}

/// The nominal and upright postures: one value per joint, each within its limits.
void checkPostures(const ProblemConfig& c, const RobotModel& model, const VecX& joints) {
  // A joint posture in the file: one value per joint of the model.
  auto checkJointCount = [&](const char* key, std::size_t count) {
    if (static_cast<int>(count) != model.nj)
      throw ConfigError(c.file + ": " + key + ": expected " + std::to_string(model.nj) +
                        " values (the joints of " + c.urdf + "), got " + std::to_string(count));
  };
  const VecX& upright_joints = c.gait.stand_up.upright_joints;
  if (upright_joints.size()) checkJointCount("stand_up.upright_joints", upright_joints.size());
  auto checkWithinLimits = [&](const char* key, const VecX& posture) {
    const std::vector<std::string> names = model.jointNames();
    const VecX lower = model.lowerLimits(), upper = model.upperLimits();
    const bool named = key == std::string("robot.nominal_joints") && !c.nominal_joints.named.empty();
    for (int j = 0; j < model.nj; ++j)
      if (posture[j] < lower[j] || posture[j] > upper[j])
        throw ConfigError(c.file + ": " + key + (named ? "." + names[j] : "[" + std::to_string(j) + "]") +
                          ": " + std::to_string(posture[j]) + " for joint '" + names[j] +
                          "' is outside its limits [" + std::to_string(lower[j]) + ", " +
                          std::to_string(upper[j]) + "] in " + c.urdf);
  };
  checkWithinLimits("robot.nominal_joints", joints);
  if (upright_joints.size()) checkWithinLimits("stand_up.upright_joints", upright_joints);
}

/// Every contact must reach the ground at the nominal posture (the lowest one sets the base height).
void checkContactsReachTheGround(const ProblemConfig& c, const RobotModel& model,
                                 const std::vector<int>& contacts, const VecX& q0) {
  RobotData data(model);
  forwardKinematics(model, data, q0);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const double above = framePlacement(model, data, contacts[k]).p.z() - c.ground_height;
    if (above > kContactReach)
      throw ConfigError(c.file + ": robot.contacts: '" + c.contacts[k] + "' is " + std::to_string(above) +
                        " m above the ground at robot.nominal_joints (expected every contact frame within " +
                        std::to_string(kContactReach) + " m of the ground: a foot, not a link above it)");
  }
}

/// The weights with joint_position_by_prefix spread over the joints.
OcpWeights weightsFor(const ProblemConfig& c, const RobotModel& model) {
  OcpWeights weights = c.weights;
  if (!c.joint_position_by_prefix.empty()) {
    weights.joint_position_per_joint = VecX::Constant(model.nj, weights.joint_position);
    for (const auto& [prefix, value] : c.joint_position_by_prefix) {
      const auto joints = model.jointsWithPrefix({prefix});
      if (joints.empty())
        throw ConfigError(c.file + ": weights.joint_position_by_prefix: no joint of " + model.source +
                          " starts with '" + prefix + "'");
      for (int j : joints) weights.joint_position_per_joint[j] = value;
    }
  }
  return weights;
}

}  // namespace

BuiltProblem buildProblem(const ProblemConfig& c) {
  BuiltProblem b;
  b.model = std::make_unique<RobotModel>(loadUrdf(c.urdf));
  applyLimitOverrides(c, *b.model);
  const RobotModel& model = *b.model;
  if (model.base != BaseType::Floating)
    throw ConfigError(c.file + ": robot.urdf: " + c.urdf +
                      " has a fixed base; the OCP needs a floating base");
  for (const auto& name : c.feet)
    if (!model.hasFrame(name))
      throw ConfigError(c.file + ": robot.contacts: no frame '" + name + "' in " + c.urdf +
                        " (closest: " + closestNames(name, model.frameNames()) + ")");
  for (const auto& [foot, sole] : c.soles) {
    try {
      addSoleCorners(*b.model, foot, sole);
    } catch (const ModelError& e) {
      throw ConfigError(c.file + ": robot.soles." + foot + ": " + e.what());
    }
  }
  for (const auto& name : c.contacts) b.contacts.push_back(model.frameId(name));
  const VecX joints = resolvePosture(c.nominal_joints, model, c.urdf);
  checkPostures(c, model, joints);
  const VecX q0 = standingConfiguration(model, b.contacts, joints, c.ground_height);
  checkContactsReachTheGround(c, model, b.contacts, q0);
  b.command = c.command;
  if (!c.base_height_given) b.command.base_height = q0[2];
  const MotionCommand& cmd = b.command;
  const OcpWeights weights = weightsFor(c, model);
  b.ocp = std::make_unique<OcpProblem>(OcpProblem::wholeBody(model, b.contacts, c.dt, weights, c.limits));
  std::vector<NodeReference> refs =
      gaitReferences(c.gait, cmd, referenceStartAt(model, b.contacts, q0), joints, c.dt);
  if (!c.end_effector_frame.empty()) {
    if (!model.hasFrame(c.end_effector_frame))
      throw ConfigError(c.file + ": end_effector.frame: no frame '" + c.end_effector_frame + "' in " +
                        c.urdf + " (closest: " + closestNames(c.end_effector_frame, model.frameNames()) +
                        ")");
    b.end_effector = model.frameId(c.end_effector_frame);
    b.end_effector_path = c.end_effector_path;
    RobotData data(model);
    forwardKinematics(model, data, q0);
    b.end_effector_origin = framePlacement(model, data, b.end_effector).p;
    b.ocp->setEndEffector(b.end_effector);
    setEndEffectorReferences(b.end_effector_path, b.end_effector_origin, 0.0, c.dt, refs);
  }
  b.ocp->setReferences(std::move(refs));
  b.ocp->setInitialState(q0, VecX::Zero(model.nv));
  b.initial_guess = b.ocp->constantTrajectory(q0, VecX::Zero(model.nv));
  return b;
}

}  // namespace dwmpc

namespace dwmpc {

SuiteConfig loadSuiteConfig(const std::string& path) {
  const toml::table root = parseTomlFile(path);
  const TomlTable top(&root, path, "");
  top.allowOnly({"suite", "case"});
  SuiteConfig s;
  s.file = path;
  const TomlTable suite = top.table("suite");
  suite.allowOnly({"name"});
  s.name = suite.string("name", fs::path(path).stem().string());
  const toml::array* cases = root["case"].as_array();
  if (!cases || cases->empty()) throw ConfigError(path + ": case: expected at least one [[case]] table");
  for (std::size_t i = 0; i < cases->size(); ++i) {
    const toml::table* t = (*cases)[i].as_table();
    const std::string where = "case[" + std::to_string(i) + "]";
    if (!t) throw ConfigError(path + ": " + where + ": expected a table");
    const TomlTable c(t, path, where);
    c.allowOnly({"problem", "nodes", "backends", "options"});
    SuiteCase sc;
    sc.suite_file = path;
    sc.problem = pathBeside(path, c.requiredString("problem"));
    sc.nodes = static_cast<int>(c.integer("nodes", 0, 1, 1000));
    sc.backends = c.strings("backends");
    if (sc.backends.empty()) throw ConfigError(c.where("backends") + ": expected at least one backend");
    const TomlTable opts = c.table("options");
    if (const auto* ot = static_cast<const toml::table*>(opts.raw()))
      for (const auto& [k, v] : *ot)
        sc.options[std::string(k.str())] = solverOptionsFrom(opts.table(std::string(k.str())));
    s.cases.push_back(std::move(sc));
  }
  return s;
}

}  // namespace dwmpc
