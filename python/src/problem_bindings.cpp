// Problems, trajectories and solvers in Python: a problem from its TOML file (the same
// validation and messages as the command line), its standing guess as arrays, and a
// backend by name from the registry, solving with the GIL released.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/config/toml_file.hpp>
#include <dwmpc/solver/configured_solver.hpp>

#include "bindings.hpp"
#include "config_dicts.hpp"

namespace py = pybind11;

namespace dwmpc::python {

namespace {

/// One row per node.
MatX stacked(const std::vector<VecX>& rows) {
  MatX out(static_cast<Eigen::Index>(rows.size()), rows.empty() ? 0 : rows[0].size());
  for (std::size_t k = 0; k < rows.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
  return out;
}

void unstack(const MatX& in, std::vector<VecX>& rows, const char* name) {
  const auto n = static_cast<Eigen::Index>(rows.size());
  const Eigen::Index width = rows.empty() ? 0 : rows[0].size();
  if (in.rows() != n || in.cols() != width)
    throw py::value_error(std::string(name) + ": expected an array of shape (" + std::to_string(n) + ", " +
                          std::to_string(width) + "), got (" + std::to_string(in.rows()) + ", " +
                          std::to_string(in.cols()) + ")");
  for (Eigen::Index k = 0; k < n; ++k) rows[k] = in.row(k).transpose();
}

/// A Python dict of backend options: bool, int, float or str values.
SolverOptions solverOptions(const py::dict& options) {
  SolverOptions out;
  for (const auto& [key, value] : options) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value))
      out[name] = value.cast<bool>();
    else if (py::isinstance<py::int_>(value))
      out[name] = value.cast<long>();
    else if (py::isinstance<py::float_>(value))
      out[name] = value.cast<double>();
    else if (py::isinstance<py::str>(value))
      out[name] = value.cast<std::string>();
    else
      throw py::type_error("options[\"" + name + "\"]: expected a bool, int, float or str, got " +
                           std::string(py::str(value.get_type().attr("__name__"))));
  }
  return out;
}

/// A backend set up on a problem. The registry is declared first so that the solver goes
/// before the plugin library it came from.
struct Solver {
  Solver(std::shared_ptr<Problem> p, const std::string& backend_name, const py::dict& options,
         const std::vector<std::string>& plugin_path)
      : problem(std::move(p)),
        registry(makeRegistry(plugin_path, problem->config)),
        backend(backend_name.empty() ? problem->config.backend : backend_name) {
    const SolverOptions extra = solverOptions(options);
    handle = makeSolver(registry, backend, problem->config, extra.empty() ? nullptr : &extra, "options");
    handle->setup(*problem->built.ocp);
  }
  std::shared_ptr<Problem> problem;
  const SolverRegistry registry;
  std::string backend;
  SolverHandle handle;
};

py::dict statisticsDict(const SolverStatistics& s) {
  py::dict d;
  d["iterations"] = s.iterations;
  d["cost"] = s.cost;
  d["violation"] = s.violation;
  d["stationarity"] = s.stationarity;
  d["complementarity"] = s.complementarity;
  d["total_seconds"] = s.total_seconds;
  d["iteration_seconds"] = s.iteration_seconds;
  d["cost_history"] = s.cost_history;
  d["violation_history"] = s.violation_history;
  return d;
}

/// solve or rti_step on a copy of the trajectory (the problem's standing guess when none),
/// the GIL released while the backend runs.
py::tuple run(Solver& s, const std::optional<OcpTrajectory>& start, bool rti) {
  OcpTrajectory w = start ? *start : s.problem->built.initial_guess;
  SolverStatus status;
  {
    py::gil_scoped_release release;
    status = rti ? s.handle->rtiStep(w) : s.handle->solve(w);
  }
  py::dict stats = statisticsDict(s.handle->statistics());
  stats["status"] = toString(status);
  stats["failed"] = isFailure(status);
  return py::make_tuple(stats, w);
}

}  // namespace

void bindProblem(py::module_& m) {
  py::class_<OcpTrajectory>(m, "Trajectory", R"(States and controls over the horizon, one row per node.

q (N+1, nq), v (N+1, nv), tau (N, nj), forces (N, 3 per contact), a (N, nv). Reading an
attribute gives a copy; assigning one checks its shape.)")
      .def(py::init<const OcpTrajectory&>(), py::arg("other"), "a copy")
      .def_property_readonly("horizon", [](const OcpTrajectory& w) { return static_cast<int>(w.tau.size()); })
      .def_property(
          "q", [](const OcpTrajectory& w) { return stacked(w.q); },
          [](OcpTrajectory& w, const MatX& x) { unstack(x, w.q, "q"); })
      .def_property(
          "v", [](const OcpTrajectory& w) { return stacked(w.v); },
          [](OcpTrajectory& w, const MatX& x) { unstack(x, w.v, "v"); })
      .def_property(
          "tau", [](const OcpTrajectory& w) { return stacked(w.tau); },
          [](OcpTrajectory& w, const MatX& x) { unstack(x, w.tau, "tau"); })
      .def_property(
          "forces", [](const OcpTrajectory& w) { return stacked(w.lambda); },
          [](OcpTrajectory& w, const MatX& x) { unstack(x, w.lambda, "forces"); })
      .def_property(
          "a", [](const OcpTrajectory& w) { return stacked(w.a); },
          [](OcpTrajectory& w, const MatX& x) { unstack(x, w.a, "a"); });

  py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem",
                                                "An optimal control problem from its TOML file.")
      .def_static(
          "from_toml",
          [](const std::string& path) { return std::make_shared<Problem>(loadProblemConfig(path)); },
          py::arg("path"),
          "Loads and builds configs/problems/*.toml; raises ConfigError naming the file and the key.")
      .def_static(
          "from_dict",
          [](const py::dict& d, const std::string& base_dir) {
            const toml::table root = tomlTable(d);
            return std::make_shared<Problem>(readProblemConfig(root, dictDocumentName(base_dir, "problem")));
          },
          py::arg("problem"), py::arg("base_dir") = "",
          R"(Builds a problem from a dict with the tables of a problem file ({"robot": {"urdf": ...},
"horizon": {...}, ...}): the same checks and messages as from_toml, naming the key. Paths
are relative to base_dir (default: the working directory).)")
      .def_property_readonly("file", [](const Problem& p) { return p.config.file; })
      .def_property_readonly("horizon", [](const Problem& p) { return p.built.ocp->horizon(); })
      .def_property_readonly(
          "dt", [](const Problem& p) { return p.config.dt; }, "node durations [s]")
      .def_property_readonly("contacts", [](const Problem& p) { return p.config.contacts; })
      .def_property_readonly(
          "backend", [](const Problem& p) { return p.config.backend; }, "the file's solver.backend")
      .def_property_readonly(
          "model", [](const Problem& p) { return p.robot; }, "the problem's robot (RobotModel)")
      .def_property_readonly(
          "initial_guess", [](const Problem& p) { return p.built.initial_guess; },
          "the standing guess every solve starts from (a copy)");

  py::class_<Solver>(m, "Solver", R"(A backend by name (a plugin found by the registry) set up on a problem.

Solver(problem, backend=None, options=None, plugin_path=[]): backend defaults to the
problem file's, whose [solver.options] it then takes; options (a dict) come on top.)")
      .def(py::init([](std::shared_ptr<Problem> p, const std::optional<std::string>& backend,
                       const std::optional<py::dict>& options, const std::vector<std::string>& plugin_path) {
             return std::make_unique<Solver>(std::move(p), backend.value_or(""), options.value_or(py::dict()),
                                             plugin_path);
           }),
           py::arg("problem"), py::arg("backend") = py::none(), py::arg("options") = py::none(),
           py::arg("plugin_path") = std::vector<std::string>{})
      .def_property_readonly("backend", [](const Solver& s) { return s.backend; })
      .def(
          "solve", [](Solver& s, const std::optional<OcpTrajectory>& w) { return run(s, w, false); },
          py::arg("start") = py::none(),
          "Solves to convergence from start (default: the standing guess); returns (statistics dict, "
          "Trajectory).")
      .def(
          "rti_step", [](Solver& s, const std::optional<OcpTrajectory>& w) { return run(s, w, true); },
          py::arg("start") = py::none(),
          "One real-time iteration from start; returns (statistics dict, Trajectory).")
      .def("reset_warm_start", [](Solver& s) { s.handle->resetWarmStart(); });

  m.def(
      "backends",
      [](const std::vector<std::string>& plugin_path) {
        SolverRegistry registry;
        for (const auto& d : plugin_path) registry.addSearchPath(d);
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& b : registry.available()) out.emplace_back(b.name, b.path);
        return out;
      },
      py::arg("plugin_path") = std::vector<std::string>{}, "(name, plugin file) of every backend found");
}

}  // namespace dwmpc::python
