// The MPC of a closed-loop scenario in Python: the same problem, split, engine, joint-level
// gains and first plan as `dwmpc sim`, ticked from a user's own loop; the scenario's
// seeded pushes; the plan and the consensus report of the last tick.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <dwmpc/mujoco/ground_height_check.hpp>
#include <dwmpc/subsystems/config_tables.hpp>
#include <dwmpc/subsystems/push_schedule.hpp>
#include <dwmpc/subsystems/scenario_mpc.hpp>
#include <optional>

#include "bindings.hpp"
#include "config_dicts.hpp"

namespace py = pybind11;

namespace dwmpc::python {

namespace {

/// The scenario's MPC, started (first plan made), and a RobotModel handle that keeps it
/// alive: a simulator made from the handle outlives the Mpc object.
struct Mpc {
  Mpc(const py::object& scenario, const py::object& split, const std::vector<std::string>& plugin_path,
      const std::string& base_dir) {
    ScenarioMpcOptions options;
    options.plugin_path = plugin_path;
    if (!split.is_none()) options.split = splitArgument(split, base_dir);
    mpc = std::make_shared<ScenarioMpc>(
        py::isinstance<py::dict>(scenario)
            ? readScenarioConfig(tomlTable(scenario), dictDocumentName(base_dir, "scenario"))
            : loadScenarioConfig(pathArgument(scenario, "scenario")),
        options);
    robot = std::make_shared<Robot>(std::shared_ptr<const RobotModel>(mpc, &mpc->model()));
    py::gil_scoped_release release;
    start_report = mpc->start();
  }
  std::shared_ptr<ScenarioMpc> mpc;
  std::shared_ptr<Robot> robot;
  ConsensusReport start_report;
  std::optional<MpcTick> last;  // none before the first step
  double tick_seconds = 0.0;    // the last step's time in C++: the tick and its command

  /// The plan is made at the last tick and shifted forward only: t must be at or after it.
  void checkTime(double t, const char* what) const {
    const double last_tick = mpc->controller().lastTickTime();
    if (!std::isfinite(t) || t < last_tick)
      throw py::value_error(std::string("t: expected a finite time at or after the last tick (") +
                            std::to_string(last_tick) + " s) " + what + ", got " + std::to_string(t));
  }
};

py::tuple commandTuple(const MpcCommand& c) { return py::make_tuple(c.tau_ff, c.q_des, c.v_des); }

py::dict tickDict(const MpcTick& t, const ConsensusEngine& engine) {
  py::dict d;
  d["status"] = toString(t.status);
  d["failed"] = t.status == ConsensusStatus::SubsystemFailed;
  d["failure"] = t.failure;
  d["residual"] = t.residual;
  d["force_residual"] = t.force_residual;
  d["node_residual"] = t.node_residual;
  d["violation"] = t.violation;
  d["slowest_seconds"] = t.slowest_seconds;
  d["wall_seconds"] = t.wall_seconds;
  py::dict per_subsystem;
  for (std::size_t i = 0; i < engine.subsystems().size() && i < t.subsystem_seconds.size(); ++i)
    per_subsystem[py::str(engine.subsystems()[i].name)] = t.subsystem_seconds[i];
  d["subsystem_seconds"] = per_subsystem;
  return d;
}

/// Checks the measured state's sizes.
void checkState(const RobotModel& model, const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& v) {
  checkSize(q, model.nq, "q", "configuration");
  checkSize(v, model.nv, "v", "velocity");
}

}  // namespace

void bindMpc(py::module_& m) {
  py::class_<ScheduledPush>(m, "Push", "A world-frame force [N] on the trunk over [begin, end) [s].")
      .def_readonly("begin", &ScheduledPush::begin)
      .def_readonly("end", &ScheduledPush::end)
      .def_property_readonly("force", [](const ScheduledPush& p) { return Vec3(p.force); })
      .def("__repr__", [](const ScheduledPush& p) {
        return "Push(begin=" + std::to_string(p.begin) + ", end=" + std::to_string(p.end) + ", force=[" +
               std::to_string(p.force.x()) + ", " + std::to_string(p.force.y()) + ", " +
               std::to_string(p.force.z()) + "])";
      });
  py::class_<PushSchedule>(m, "PushSchedule", "The seeded pushes of a run, as `dwmpc sim --seed` gives them.")
      .def(
          "at", [](const PushSchedule& s, double t) { return Vec3(s.at(t)); }, py::arg("t"),
          "the force [N] at time t (zero between pushes)")
      .def_property_readonly("pushes", &PushSchedule::pushes);

  m.def(
      "joint_torques",
      [](const VecX& kp, const VecX& kd, const std::tuple<VecX, VecX, VecX>& command, const VecX& q,
         const VecX& v) {
        const auto& [tau_ff, q_des, v_des] = command;
        const Eigen::Index nj = tau_ff.size();
        checkSize(kp, nj, "kp", "one gain per moving joint");
        checkSize(kd, nj, "kd", "one gain per moving joint");
        checkSize(q_des, nj, "command q_des", "one position per moving joint");
        checkSize(v_des, nj, "command dq_des", "one rate per moving joint");
        if (q.size() < nj || v.size() < nj)
          throw py::value_error("q, v: expected the robot's configuration and velocity, got " +
                                std::to_string(q.size()) + " and " + std::to_string(v.size()) +
                                " entries for " + std::to_string(nj) + " joints");
        JointGains gains;
        gains.kp = kp;
        gains.kd = kd;
        VecX tau(nj);
        jointTorques(gains, tau_ff, q_des, v_des, q, v, tau);
        return tau;
      },
      py::arg("kp"), py::arg("kd"), py::arg("command"), py::arg("q"), py::arg("v"),
      R"(The joint-level law tau = tau_ff + kp (q_des - q[7:]) + kd (dq_des - v[6:]) for command =
(tau_ff, q_des, dq_des), computed by the same compiled code as `dwmpc sim`: a Python loop
that uses it follows the command line's run bit for bit. The same law in NumPy differs in
the last bit where the build fuses multiply-adds (FMA), and a closed loop grows that.)");

  py::class_<Mpc>(m, "Mpc",
                  R"(The MPC of a closed-loop scenario (configs/scenarios/*.toml), as `dwmpc sim` runs it.

Mpc(scenario, split=None, plugin_path=[], base_dir="") loads the scenario's problem and
split (split overrides it: e.g. configs/splits/centralized.toml), makes each subsystem's
backend and the first plan (a full solve at rest at the standing pose). scenario and split
are files, or dicts with the tables of such files (their paths relative to base_dir,
default the working directory). Raises ConfigError naming the file and key, PluginError
for a backend that cannot be loaded.

A closed loop, the same as `dwmpc sim` (examples/python/closed_loop.py):

    mpc = dwmpc.Mpc("configs/scenarios/quadruped_trot_push.toml")
    sim = mpc.simulator()                  # at the standing pose, at rest
    kp, kd = mpc.joint_gains(sim)          # refused when unstable at sim.timestep
    every = round(mpc.period / sim.timestep)
    for i in range(steps):
        t = i * sim.timestep
        q, v = sim.state()
        if i % every == 0 and i > 0:
            tau_ff, q_des, dq_des = mpc.step(t, q, v)    # an MPC tick
        else:
            tau_ff, q_des, dq_des = mpc.command_at(t)    # the plan between ticks
        sim.set_joint_torques(dwmpc.joint_torques(kp, kd, (tau_ff, q_des, dq_des), q, v))
        sim.step()

Arrays are NumPy float64: q (nq,) with the base position and quaternion (w, x, y, z) first,
v (nv,) with the base twist first; the commands have one entry per moving joint.)")
      .def(py::init<const py::object&, const py::object&, const std::vector<std::string>&,
                    const std::string&>(),
           py::arg("scenario"), py::arg("split") = py::none(),
           py::arg("plugin_path") = std::vector<std::string>{}, py::arg("base_dir") = "")
      .def_property_readonly(
          "scenario", [](const Mpc& m) { return m.mpc->scenario().file; }, "the scenario file")
      .def_property_readonly(
          "problem", [](const Mpc& m) { return m.mpc->scenario().problem; }, "the problem file")
      .def_property_readonly(
          "split", [](const Mpc& m) { return m.mpc->splitFile(); }, "the split file")
      .def_property_readonly(
          "mjcf", [](const Mpc& m) { return m.mpc->scenario().mjcf; }, "the MuJoCo model file")
      .def_property_readonly(
          "duration", [](const Mpc& m) { return m.mpc->scenario().duration; }, "the scenario's run [s]")
      .def_property_readonly(
          "period", [](const Mpc& m) { return m.mpc->period(); }, "[s] between ticks (1 / scenario.mpc_rate)")
      .def_property_readonly(
          "commanded_velocity", [](const Mpc& m) { return Vec3(m.mpc->built().command.base_velocity); },
          "the problem's base velocity command [m/s], world frame")
      .def_property_readonly(
          "subsystems", [](const Mpc& m) { return subsystemNames(m.mpc->engine()); },
          "the split's subsystem names")
      .def_property_readonly(
          "model", [](const Mpc& m) { return m.robot; }, "the MPC's robot (RobotModel)")
      .def_property_readonly(
          "nominal_q", [](const Mpc& m) { return VecX(m.mpc->nominalConfiguration()); },
          "the standing configuration the run starts from, at rest")
      .def(
          "simulator",
          [](const Mpc& m) {
            auto sim = std::make_unique<Sim>(m.robot, m.mpc->scenario().mjcf, m.mpc->config().feet);
            sim->sim.setState(m.mpc->nominalConfiguration(), VecX::Zero(m.mpc->model().nv));
            checkGroundHeight(sim->sim, m.mpc->config(), m.mpc->scenario().mjcf);
            return sim;
          },
          "A new MuJoCo Simulator of the scenario's MJCF at the standing pose, at rest; raises ConfigError "
          "when the problem's ground height does not put the feet on its floor.")
      .def(
          "joint_gains",
          [](const Mpc& m, const Sim& sim) {
            const JointGains g = m.mpc->gains(sim.sim.massMatrix(), sim.sim.timestep());
            return py::make_tuple(g.kp, g.kd);
          },
          py::arg("simulator"),
          "(kp, kd) per joint for tau = tau_ff + kp (q_des - q) + kd (dq_des - v): derived from the "
          "simulated robot's inertia at its current (standing) pose and the scenario's [low_level]; raises "
          "ConfigError naming the joint when they are unstable at the simulator's physics step.")
      .def(
          "pushes",
          [](const Mpc& m, std::optional<double> duration, unsigned seed) {
            const ScenarioConfig& sc = m.mpc->scenario();
            const double d = duration.value_or(sc.duration);
            if (!(d > 0.0)) throw py::value_error("duration: expected > 0 s, got " + std::to_string(d));
            return PushSchedule(sc.pushes, pushForceBound(sc.pushes, m.mpc->model().totalMass()), d, seed);
          },
          py::arg("duration") = py::none(), py::arg("seed") = 1,
          "The scenario's pushes over a run of duration [s] (default: the scenario's) with this seed, as "
          "`dwmpc sim --seed` schedules them (a PushSchedule).")
      .def(
          "step",
          [](Mpc& m, double t, const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& v) {
            checkState(m.mpc->model(), q, v);
            m.checkTime(t, "for the next tick");
            const MpcCommand* c;
            {
              py::gil_scoped_release release;
              const auto begin = std::chrono::steady_clock::now();
              const MpcTick& tick = m.mpc->update(t, q, v);
              c = &m.mpc->commandAt(t);
              m.tick_seconds =
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
              m.last = tick;  // a copy for Python: part of the binding's cost
            }
            return commandTuple(*c);
          },
          py::arg("t"), py::arg("q"), py::arg("v"),
          "One MPC tick at time t [s] (at or after the last tick) with the measured state (GIL released): "
          "shifts the plan, rebuilds "
          "the gait references, takes the scenario's ADMM iterations. Returns (tau_ff, q_des, dq_des) at t. "
          "A failed subsystem does not raise: last_tick says so and the plan is the last good one.")
      .def(
          "command_at",
          [](Mpc& m, double t) {
            m.checkTime(t, "for its plan");
            return commandTuple(m.mpc->commandAt(t));
          },
          py::arg("t"), "(tau_ff, q_des, dq_des) of the last tick's plan at time t [s], between ticks.")
      .def_property_readonly(
          "last_tick",
          [](const Mpc& m) -> py::object {
            if (!m.last) return py::none();
            py::dict d = tickDict(*m.last, m.mpc->engine());
            d["tick_seconds"] = m.tick_seconds;
            return d;
          },
          "The last tick's consensus report: status, failure, residual (and per node), force_residual, "
          "violation, times "
          "(tick_seconds: the step's time in C++, the tick and its command, without the call from "
          "Python); None before the first step.")
      .def_property_readonly(
          "start_report", [](const Mpc& m) { return consensusReportDict(m.start_report); },
          "The start-up iterations' consensus report (status, iterations, residual history).")
      .def_property_readonly(
          "plan", [](const Mpc& m) { return m.mpc->engine().trajectory(); },
          "The consensus plan over the horizon (a Trajectory copy).")
      .def(
          "local_plan", [](const Mpc& m, int i) { return localPlan(m.mpc->engine(), i); },
          py::arg("subsystem"), "Subsystem i's own plan (a Trajectory copy).");
}

}  // namespace dwmpc::python
