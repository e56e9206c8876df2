#include "init_files.hpp"

#include <algorithm>
#include <cmath>
#include <dwmpc/model/mjcf_writer.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/mujoco/mjcf_validation.hpp>
#include <sstream>

namespace dwmpc::app {

namespace {

constexpr double kShippedMass = 24.9;  // [kg] the quadruped the shipped weights were tuned on

std::string num(double x, int digits = 4) {
  std::ostringstream s;
  s.precision(digits);
  s << x;
  return s.str();
}

std::string quoted(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", \"" : "\"") + names[i] + "\"";
  return out + "]";
}

std::vector<std::string> jointNamesOf(const RobotModel& model, const std::vector<const Limb*>& limbs) {
  const auto all = model.jointNames();
  std::vector<std::string> names;
  for (const Limb* l : limbs)
    for (int j : l->joints) names.push_back(all[j]);
  return names;
}

std::vector<std::string> feetOf(const std::vector<const Limb*>& limbs) {
  std::vector<std::string> feet;
  for (const Limb* l : limbs)
    if (l->leg) feet.push_back(l->foot);
  return feet;
}

const char* kSolverOptions =
    "# mu_rti: a smoother barrier, fewer truncated Newton steps; block_tridiagonal: the Schur\n"
    "# complement by dense node blocks instead of CHOLMOD (same step, faster at these sizes)\n"
    "options = { mu_rti = 1e-2, schur_factorization = \"block_tridiagonal\" }\n";

std::string subsystem(const RobotModel& model, const std::string& name,
                      const std::vector<const Limb*>& limbs) {
  std::ostringstream s;
  s << "[subsystems." << name << "]\n";
  s << "joints = " << quoted(jointNamesOf(model, limbs)) << "\n";
  const auto feet = feetOf(limbs);
  if (!feet.empty()) s << "contacts = " << quoted(feet) << "\n";
  s << "backend = \"sqp\"\n";
  if (feet.empty())
    s << "owns_base = false  # no contacts: it takes the base motion of the consensus as a parameter\n";
  s << kSolverOptions << "\n";
  return s.str();
}

std::string consensusSection(int subsystems) {
  std::ostringstream s;
  s << "# Consensus ADMM as in the shipped quadruped split (tuned with `dwmpc study convergence`).\n"
    << "[consensus]\n"
    << "rho = 300.0        # on the base twist residual\n"
    << "share_contact_forces = true  # every subsystem with the base optimises copies of all feet's forces\n"
    << "rho_force = 0.1    # consensus on those copies [1/N^2]\n"
    << "tolerance = 1e-3   # on ||r||_2\n"
    << "max_iterations = 50\n"
    << "local = \"newton_step\"\n"
    << "exchange_sensitivities = true  # price each subsystem's effect on the others' dynamics\n";
  if (subsystems > 2) s << "sensitivity_relaxation = 0.1   # damped prices: more than two subsystems\n";
  return s.str();
}

bool soles(const std::vector<const Limb*>& legs) {
  return std::any_of(legs.begin(), legs.end(), [](const Limb* l) { return l->flat; });
}

std::vector<const Limb*> others(const RobotAnatomy& a) {
  std::vector<const Limb*> out;
  for (const Limb& l : a.limbs)
    if (!l.leg && !l.joints.empty()) out.push_back(&l);
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

double massScaledWeight(double shipped, double mass) { return shipped * std::pow(kShippedMass / mass, 2); }
double stepFrequency(double h) { return std::clamp(1.35 * std::sqrt(0.3 / std::max(h, 0.05)), 1.35, 2.5); }
double stepHeight(double h) { return std::min(0.10, 0.35 * h); }

bool flatFootedBiped(const RobotAnatomy& anatomy) {
  const auto legs = anatomy.legs();
  return legs.size() == 2 && legs[0]->flat && legs[1]->flat;
}

std::vector<Motion> motionsFor(const RobotAnatomy& anatomy) {
  if (!flatFootedBiped(anatomy)) return {{"trot", 0.3, true}};
  return {{"walk", 0.2, true}, {"step", 0.0, true}, {"balance", 0.0, false}};
}

std::string defaultSplitFile(const RobotAnatomy& anatomy) {
  if (anatomy.quadruped() && !anatomy.legs().front()->role.empty())
    return others(anatomy).empty() ? "split_front_back.toml" : "split_three_way.toml";
  return "split_per_limb.toml";
}

std::string motionText(const Motion& m) {
  if (m.name == "step") return "stepping in place";
  if (m.name == "balance") return "standing balance";
  return "a " + m.name + " at " + num(m.speed) + " m/s";
}

/// trot.toml (walk.toml, step.toml, balance.toml): the motion's problem, with the robot's
/// feet, pose, gait and mass-scaled weights.
std::string problemFile(const RobotInitPlan& plan, const std::vector<const Limb*>& legs,
                        const std::string& mjcf_name, const Motion& motion) {
  const RobotModel& model = *plan.model;
  const double mass = model.totalMass();
  const bool walk = flatFootedBiped(plan.anatomy);
  const double speed = motion.speed;
  std::ostringstream p;
  p << "# " << model.name << ": " << motionText(motion)
    << " for the closed loop, written by `dwmpc robot init` from\n"
    << "# " << plan.urdf_source << ". Edit freely; `dwmpc robot init` again overwrites it.\n"
    << "[robot]\n"
    << "urdf = \"" << plan.urdf << "\"\n"
    << "contacts = " << quoted(feetOf(legs)) << "  # each leg's foot: its lowest leaf link\n"
    << "ground_height = " << num(plan.ground_height)
    << "  # [m] the contact frames above the floor when the foot\n"
    << "                       # " << (soles(legs) ? "soles" : "spheres") << " of " << mjcf_name
    << (soles(legs) ? " touch it (the contacts are the soles' corners)\n\n"
                    : " touch it (their radius and offset)\n\n");
  if (soles(legs)) {
    p << "# Flat feet: the bottom face of each foot's collision box, in the foot frame; its four\n"
      << "# corners are the OCP's contacts (a friction pyramid each, the centre of pressure free on the "
         "sole).\n"
      << "[robot.soles]\n";
    for (const Limb* l : legs)
      if (l->flat)
        p << l->foot << " = { length = " << num(l->sole.length) << ", width = " << num(l->sole.width)
          << ", centre = [" << num(l->sole.centre.x()) << ", " << num(l->sole.centre.y()) << ", "
          << num(l->sole.centre.z()) << "] }\n";
    p << "\n";
  }
  p << "# The standing pose by joint name (" << plan.pose.from << ").\n[robot.nominal_joints]\n";
  const auto names = model.jointNames();
  for (int j = 0; j < model.nj; ++j)
    p << names[j] << " = " << num(std::round(plan.pose.joints[j] * 1e6) / 1e6 + 0.0, 6)
      << "\n";  // no -0, no 1e-10
  std::vector<double> phases;
  for (const Limb* l : legs)
    phases.push_back((l->role == "FR" || l->role == "HL" || l->role == "R") ? 0.5 : 0.0);
  if (legs.size() != 4 && legs.size() != 2)
    for (std::size_t k = 0; k < legs.size(); ++k) phases[k] = k % 2 == 0 ? 0.0 : 0.5;
  // Bipeds too: Talos on 25 nodes of 0.02 s at 50 Hz (real time on two cores) walks healthy
  // under pushes in 3 of 10 runs, on these in 5 of 10 (docs/benchmarks.md section 12).
  p << "\n[horizon]\nnodes = 50\ndt = 0.01\n\n[gait]\n";
  if (walk && !motion.stepping)
    p << "duty_factor = 1.0  # both feet down throughout\nstep_frequency = 1.0\nstep_height = 0.05\n";
  else if (walk)
    p << "# A walk: each foot in stance 70 % of the cycle, so both are down for 20 % of each step\n"
      << "# (double support); one cycle a second with 5 cm steps (Talos walks at 0.2 m/s on them)\n"
      << "duty_factor = 0.7\nstep_frequency = 1.0\nstep_height = 0.05\n";
  else
    p << "duty_factor = 0.65\n"
      << "# The shipped quadruped's 1.35 Hz and 0.10 m for a base " << num(plan.standing_height, 3)
      << " m high: lower robots step faster, as sqrt(g / h), and lower (35 % of h)\n"
      << "step_frequency = " << num(stepFrequency(plan.standing_height), 3) << "\n"
      << "step_height = " << num(stepHeight(plan.standing_height), 3) << "\n";
  p << "phase_offsets = [";
  for (std::size_t k = 0; k < phases.size(); ++k) p << (k ? ", " : "") << phases[k];
  p << "]  #";
  for (const Limb* l : legs) p << " " << (l->role.empty() ? l->name : l->role);
  p << (legs.size() == 4 ? ": trot (diagonal pairs)" : ": alternating") << "\n\n"
    << "[command]\nbase_velocity = [" << num(speed) << ", 0.0, 0.0]\n";
  if (speed > 0.0)
    p << "ramp_time = 1.0  # [s] from standing to " << num(speed)
      << " m/s: a first step at full speed can fling a light\n"
      << "                 # shank past its velocity limit (ANYmal C's knees, docs/benchmarks.md)\n";
  p << "\n"
    << "# The shipped quadruped's weights; those on forces and torques scaled by (24.9 kg / " << num(mass, 3)
    << " kg)^2\n# so that a force as a share of the robot's weight costs the same.\n"
    << "[weights]\nstance_foot_velocity = 1e4  # no-slip as a penalty: a landing or a push cannot make the "
       "plan infeasible\n"
    << "contact_force = " << num(massScaledWeight(2e-2, mass), 3) << "\n"
    << "torque = " << num(massScaledWeight(1e-2, mass), 3) << "\n";
  if (speed == 0.0)
    p << "# Standing or stepping in place, the MPC holds the base over the feet, as firmly as its\n"
      << "# height: with the default 10 Talos creeps forward as it balances (docs/benchmarks.md)\n"
      << "base_position = [1e3, 1e3, 1e3]\n";
  p << "\n";
  if (walk) {
    p << "# The upper body held near its pose: free, the whole-body MPC swings the arms to their torque\n"
      << "# limits and diverges within 4 s of walking (Talos, docs/benchmarks.md section 8).\n"
      << "[weights.joint_position_by_prefix]\n";
    for (const Limb* l : others(plan.anatomy))
      for (int j : l->joints) p << names[j] << " = 1e3\n";
    p << "\n";
  }
  p << "[limits]\nmax_normal_force = " << num(std::ceil(2.0 * mass * 9.81 / 10.0) * 10.0)
    << "  # [N] per foot: twice the robot's weight\n";
  if (!plan.guessed_torque.empty()) {
    p << "# The URDF gives no usable effort for these joints: three times the torque holding the\n"
      << "# standing pose (a guess: put the motors' limits here).\n[limits.torque]\n";
    for (const auto& [j, t] : plan.guessed_torque) p << names[j] << " = " << num(t, 3) << "\n";
  }
  p << "\n[solver]\nbackend = \"sqp\"\n\n[solver.options]\nmax_iterations = 100\n";
  return p.str();
}

/// text as "# " comment lines of at most 90 characters, broken at spaces.
std::string commentWrapped(const std::string& text) {
  std::istringstream words(text);
  std::string out, line, word;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > 88) {
      out += "# " + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return line.empty() ? out : out + "# " + line + "\n";
}

/// trot_push.toml (walk_push.toml, ...): the motion's closed-loop scenario with the shipped
/// quadruped's settings.
std::string scenarioFile(const RobotInitPlan& plan, const std::string& mjcf_name, const Motion& motion) {
  const RobotModel& model = *plan.model;
  const RobotAnatomy& a = plan.anatomy;
  const double mass = model.totalMass();
  const auto names = model.jointNames();
  // A humanoid's settings differ from the quadruped's where its suites measured them to
  // (docs/benchmarks.md, the humanoid on flat feet).
  const bool humanoid = flatFootedBiped(a);
  std::ostringstream c;
  for (const std::string& line : unsupportedFor(plan)) c << commentWrapped("NOT SUPPORTED YET: " + line);
  c << "# " << model.name << ": " << motionText(motion)
    << " for 5 s under random pushes, the distributed MPC at " << (humanoid ? "50" : "100") << " Hz\n"
    << "# in MuJoCo (written by `dwmpc robot init`; the settings of the shipped "
    << (humanoid ? "quadruped's scenario where\n# not said otherwise" : "quadruped's scenario") << ").\n"
    << "[scenario]\nproblem = \"" << motion.name << ".toml\"\nsplit = \"" << defaultSplitFile(a)
    << "\"  # --split overrides; split_centralized.toml for the baseline\n"
    << "mjcf = \"" << mjcf_name << "\"\nduration = 5.0       # [s] of simulated time\n"
    << "startup_iterations = 30  # ADMM iterations of the first solve, before the clock runs\n";
  if (humanoid)
    c << "mpc_rate = 50.0      # [Hz] a tick every two nodes (dt = 0.01 s): three linearisations fit its "
         "period\n"
      << "iterations_per_tick = 3  # linearisations per tick: with two the walk flipped its plan every "
         "tick\n\n"
      << "# Consensus weights over the split file's: a stronger base-twist consensus and the shared\n"
      << "# forces' copies free (rho_force 0.01 and 0.1 made standing balance fall; Talos suites).\n"
      << "[consensus]\nrho = 500.0\nrho_force = 0.0\nexchange_sensitivities = false\n\n";
  else
    c << "mpc_rate = 100.0     # [Hz] one node (dt = 0.01 s) per tick\n"
      << "iterations_per_tick = 2  # linearisations per tick: push recovery (docs/benchmarks.md)\n\n"
      << "# Consensus weights over the split file's: a stronger base-twist consensus and a light one\n"
      << "# on the shared forces (the A1, B1 and ANYmal C suites of docs/benchmarks.md).\n"
      << "[consensus]\nrho = 1000.0\nrho_force = 0.01\nexchange_sensitivities = false\n\n";
  c << "[low_level]          # tau = tau_ff + kp (q_des - q) + kd (dq_des - dq), at the physics rate\n"
    << "# Gains per joint from its reflected inertia I at the standing pose: kp = I w^2, kd = 2 zeta I w;\n"
    << "# kp / kd = a number, or per joint / prefix, e.g. kd = { " << names.front() << " = 1.0 }.\n"
    << "bandwidth = 15.0     # [Hz]\ndamping_ratio = 1.5\n"
    << "reference = \"interpolated\"  # the plan's state at the time: no step in the PD error at a tick\n\n"
    << "[pushes]             # seeded: one push per interval, at a random time within it\n"
    << "max_velocity_change = 0.12  # [m/s] impulse per kg: " << num(0.12 * mass / 0.1, 3) << " N x 0.1 s on "
    << num(mass, 3)
    << " kg\nduration = 0.1       # [s]\ninterval = 1.0       # [s]\nstart = 0.5          # [s] no push "
       "before\n";
  return c.str();
}

std::vector<std::string> unsupportedFor(const RobotInitPlan& plan) {
  const std::size_t legs = plan.anatomy.legs().size();
  if (legs >= 4 || flatFootedBiped(plan.anatomy)) return {};
  // Measured with the written files: Bolt falls after 0.8 s (distributed) and 1.1 s
  // (centralised), Talos on its box feet after 0.9 s and 1.3 s (docs/benchmarks.md).
  return {std::to_string(legs) + (legs == 1 ? " leg" : " legs") +
          " on point feet: the robot cannot stand still on them, and the written gait (the "
          "quadruped's trot, alternating) is not known to walk it; the public biped and humanoid "
          "fall within 1.4 s. dwmpc models each foot as one point contact."};
}

std::map<std::string, std::string> initFiles(const RobotInitPlan& plan) {
  const RobotModel& model = *plan.model;
  const std::string mjcf_name = model.name + ".xml";
  const RobotAnatomy& a = plan.anatomy;
  const auto legs = a.legs();
  std::map<std::string, std::string> files;

  for (const Motion& m : motionsFor(a)) files[m.name + ".toml"] = problemFile(plan, legs, mjcf_name, m);

  // The splits.
  files["split_centralized.toml"] =
      "# The centralised MPC: one subsystem that owns every joint and contact.\n"
      "[subsystems.whole_body]\njoint_prefixes = [\"\"]  # every joint\ncontacts = \"all\"      # every "
      "contact of the problem\n"
      "backend = \"sqp\"\n" +
      std::string(kSolverOptions);
  {
    std::ostringstream s;
    s << "# One subsystem per limb of " << model.name << ", each leg with the floating base.\n";
    for (const Limb& l : a.limbs)
      if (!l.joints.empty()) s << subsystem(model, lower(l.role.empty() ? l.name : l.role), {&l});
    int n = 0;
    for (const Limb& l : a.limbs) n += l.joints.empty() ? 0 : 1;
    s << consensusSection(n);
    files["split_per_limb.toml"] = s.str();
  }
  if (a.quadruped() && !legs.front()->role.empty()) {
    std::ostringstream s;
    const auto rest = others(a);
    s << "# The paper's quadruped split: front legs and hind legs, each with the floating base"
      << (rest.empty() ? "" : "; every other limb on its own") << ".\n"
      << subsystem(model, "front", {legs[0], legs[1]}) << subsystem(model, "hind", {legs[2], legs[3]});
    for (const Limb* l : rest) s << subsystem(model, lower(l->name), {l});
    s << consensusSection(2 + static_cast<int>(rest.size()));
    files[defaultSplitFile(a)] = s.str();
  }

  for (const Motion& m : motionsFor(a)) files[m.name + "_push.toml"] = scenarioFile(plan, mjcf_name, m);

  MjcfOptions mjcf;
  for (const Limb* l : legs) {
    if (l->flat) {
      mjcf.foot_soles[l->foot] = l->sole;
      mjcf.foot_sole_thickness = l->sole_thickness;
    } else {
      mjcf.foot_spheres[l->foot] = l->sphere;
    }
  }
  files[mjcf_name] = mjcfFromUrdf(plan.urdf_source, mjcf);
  if (const std::string refusal = mujocoRefusal(files[mjcf_name]); !refusal.empty())
    throw ModelError(plan.urdf_source +
                     ": MuJoCo refuses the MJCF written from it (nothing written): " + refusal);
  return files;
}

}  // namespace dwmpc::app
