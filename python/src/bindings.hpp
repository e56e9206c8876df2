#pragma once
// The Python module's parts, one per layer: the robot model and its dynamics, problems
// and their solvers, the MuJoCo simulator. Each adds its classes to the module.
#include <pybind11/pybind11.h>

#include <dwmpc/model/robot_data.hpp>
#include <dwmpc/model/robot_model.hpp>
#include <memory>
#include <string>

namespace dwmpc::python {

/// A robot model with its own workspace: what RobotModel is in Python. The model is shared
/// with the problems and simulators made from it, so it outlives them.
struct Robot {
  explicit Robot(std::shared_ptr<const RobotModel> m) : model(std::move(m)), data(*model) {}
  std::shared_ptr<const RobotModel> model;
  RobotData data;
};

/// Throws ValueError unless x has `expected` entries: "NAME: expected N entries (WHAT), got M".
void checkSize(const Eigen::Ref<const VecX>& x, Eigen::Index expected, const char* name, const char* what);

void bindModel(pybind11::module_& m);
void bindProblem(pybind11::module_& m);
void bindSimulator(pybind11::module_& m);

}  // namespace dwmpc::python
