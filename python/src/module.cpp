// `import dwmpc`: the robot model and its dynamics, problems and the backends that solve
// them, the distributed engine, a scenario's MPC and the MuJoCo simulator, on NumPy
// arrays. C++ errors become Python exceptions with the same messages.
#include <pybind11/pybind11.h>

#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <dwmpc/solver/subsystem_solver.hpp>

#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(dwmpc, m) {
  m.doc() =
      "dwmpc: distributed whole-body model predictive control of legged robots.\n\n"
      "RobotModel.from_urdf loads a robot; Problem.from_toml (or from_dict) a problem; Solver(problem,\n"
      "backend) solves it with a backend plugin, DistributedSolver(problem, split) by consensus ADMM;\n"
      "Mpc(scenario) is a closed-loop scenario's MPC, ticked from your own loop; Simulator steps the\n"
      "robot in MuJoCo and Renderer pictures it headless. Arrays are NumPy float64.";
  // Bad files and keys are bad values; a missing plugin is an environment error.
  py::register_exception<dwmpc::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<dwmpc::ModelError>(m, "ModelError", PyExc_ValueError);
  py::register_exception<dwmpc::SolverError>(m, "SolverError", PyExc_ValueError);
  py::register_exception<dwmpc::PluginError>(m, "PluginError", PyExc_RuntimeError);
  dwmpc::python::bindModel(m);
  dwmpc::python::bindProblem(m);
  dwmpc::python::bindSimulator(m);
  dwmpc::python::bindDistributed(m);
  dwmpc::python::bindMpc(m);
}
