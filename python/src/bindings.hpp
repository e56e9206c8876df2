#pragma once
// The Python module's parts, one per layer: the robot model and its dynamics, problems
// and their solvers, the MuJoCo simulator, the distributed engine and a scenario's MPC.
// Each adds its classes to the module.
#include <pybind11/pybind11.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/model/robot_data.hpp>
#include <dwmpc/model/robot_model.hpp>
#include <dwmpc/mujoco/simulator.hpp>
#include <memory>
#include <string>

namespace dwmpc {
struct ConsensusReport;
class ConsensusEngine;
struct OcpTrajectory;
struct SplitConfig;
}  // namespace dwmpc

namespace dwmpc::python {

/// A robot model with its own workspace: what RobotModel is in Python. The model is shared
/// with the problems and simulators made from it, so it outlives them.
struct Robot {
  explicit Robot(std::shared_ptr<const RobotModel> m) : model(std::move(m)), data(*model) {}
  std::shared_ptr<const RobotModel> model;
  RobotData data;
};

/// A simulator with the model it was made for (it keeps a reference to it).
struct Sim {
  Sim(std::shared_ptr<Robot> r, const std::string& mjcf, const std::vector<std::string>& feet)
      : robot(std::move(r)), sim(*robot->model, mjcf, feet) {}
  std::shared_ptr<Robot> robot;
  Simulator sim;
};

/// A problem loaded (from its file or a dict) and built; shared by the solvers made on it
/// (they keep pointers into its OCP).
struct Problem {
  explicit Problem(ProblemConfig c) : config(std::move(c)), built(buildProblem(config)) {
    robot = std::make_shared<Robot>(std::shared_ptr<const RobotModel>(std::move(built.model)));
  }
  ProblemConfig config;
  // Owns the model, taken out of `built` (whose model is then empty): a simulator or a Python
  // handle made from it keeps it alive after the problem. Declared before `built`, so
  // destroyed after it.
  std::shared_ptr<Robot> robot;
  BuiltProblem built;
};

/// An ADMM run's report: status, iterations, failed subsystem and failure, residual history.
pybind11::dict consensusReportDict(const ConsensusReport& report);

/// A file argument, str or os.PathLike; TypeError naming the argument otherwise.
std::string pathArgument(const pybind11::object& value, const char* name);
/// A split argument: its file, or a dict with its tables (paths relative to base_dir).
SplitConfig splitArgument(const pybind11::object& split, const std::string& base_dir);

/// The engine's subsystem names, in order.
std::vector<std::string> subsystemNames(const ConsensusEngine& engine);
/// Subsystem i's own iterate; IndexError naming the range otherwise.
OcpTrajectory localPlan(const ConsensusEngine& engine, int i);

/// Throws ValueError unless x has `expected` entries: "NAME: expected N entries (WHAT), got M".
void checkSize(const Eigen::Ref<const VecX>& x, Eigen::Index expected, const char* name, const char* what);

void bindModel(pybind11::module_& m);
void bindProblem(pybind11::module_& m);
void bindSimulator(pybind11::module_& m);
void bindDistributed(pybind11::module_& m);
void bindMpc(pybind11::module_& m);

}  // namespace dwmpc::python
