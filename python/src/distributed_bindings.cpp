// The distributed engine in Python, as `dwmpc solve --split` runs it: a problem split into
// subsystems, each with its backend, kept consistent by consensus ADMM; solve or one
// iteration, the consensus plan and each subsystem's, the residual history.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <dwmpc/solver/configured_solver.hpp>
#include <dwmpc/subsystems/config_tables.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <optional>

#include "bindings.hpp"
#include "config_dicts.hpp"

namespace py = pybind11;

namespace dwmpc::python {

namespace {

/// The split's own copy of the problem, its engine and the registry of its backends.
struct Distributed {
  Distributed(const Problem& problem, const py::object& split, const std::vector<std::string>& plugin_path,
              bool exchange_sensitivities, const std::string& base_dir)
      : distributed(problem.config, splitArgument(split, base_dir), plugin_path,
                    exchangeSensitivitiesWhenAsked(exchange_sensitivities)) {}
  RegisteredDistributedSetup distributed;
  DistributedSetup& setup() { return distributed.setup; }
  const DistributedSetup& setup() const { return distributed.setup; }
  ConsensusEngine& engine() { return *setup().dist.engine; }
  const ConsensusEngine& engine() const { return *setup().dist.engine; }
};

py::tuple run(Distributed& d, const std::optional<OcpTrajectory>& start, bool one_iteration) {
  d.engine().setTrajectory(start ? *start : d.setup().built.initial_guess);
  ConsensusReport report;
  {
    py::gil_scoped_release release;
    report = one_iteration ? d.engine().iterate() : d.engine().solve();
  }
  return py::make_tuple(consensusReportDict(report), d.engine().trajectory());
}

}  // namespace

py::dict consensusReportDict(const ConsensusReport& r) {
  py::dict d;
  d["status"] = toString(r.status);
  d["iterations"] = r.iterations;
  d["failed"] = r.status == ConsensusStatus::SubsystemFailed;
  d["failed_subsystem"] = r.failed_subsystem;
  d["failure"] = r.failure;
  std::vector<double> residual, force_residual, slowest, wall;
  for (const auto& it : r.history) {
    residual.push_back(it.residual);
    force_residual.push_back(it.force_residual);
    slowest.push_back(it.slowest_seconds);
    wall.push_back(it.wall_seconds);
  }
  d["residual_history"] = residual;
  d["force_residual_history"] = force_residual;
  d["slowest_seconds"] = slowest;
  d["wall_seconds"] = wall;
  return d;
}

SplitConfig splitArgument(const py::object& split, const std::string& base_dir) {
  return py::isinstance<py::dict>(split)
             ? readSplitConfig(tomlTable(split), dictDocumentName(base_dir, "split"))
             : loadSplitConfig(pathArgument(split, "split"));
}

std::vector<std::string> subsystemNames(const ConsensusEngine& engine) {
  std::vector<std::string> names;
  for (const auto& s : engine.subsystems()) names.push_back(s.name);
  return names;
}

OcpTrajectory localPlan(const ConsensusEngine& engine, int i) {
  const int n = static_cast<int>(engine.subsystems().size());
  if (i < 0 || i >= n)
    throw py::index_error("subsystem " + std::to_string(i) + ": expected 0.." + std::to_string(n - 1));
  return engine.localTrajectory(i);
}

std::string pathArgument(const py::object& value, const char* name) {
  if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__"))
    return py::str(py::module_::import("os").attr("fspath")(value));
  throw py::type_error(std::string(name) + ": expected a file path or a dict, got " +
                       std::string(py::str(value.get_type().attr("__name__"))));
}

void bindDistributed(py::module_& m) {
  py::class_<Distributed>(
      m, "DistributedSolver",
      R"(A problem split into subsystems and solved by consensus ADMM (`dwmpc solve --split`).

DistributedSolver(problem, split, plugin_path=[], exchange_sensitivities=False, base_dir=""):
split is a file (configs/splits/*.toml) or a dict with its tables (paths relative to
base_dir); each subsystem gets the backend its table names. Raises ConfigError naming the
split file and key.)")
      .def(py::init([](const std::shared_ptr<Problem>& problem, const py::object& split,
                       const std::vector<std::string>& plugin_path, bool exchange,
                       const std::string& base_dir) {
             return std::make_unique<Distributed>(*problem, split, plugin_path, exchange, base_dir);
           }),
           py::arg("problem"), py::arg("split"), py::arg("plugin_path") = std::vector<std::string>{},
           py::arg("exchange_sensitivities") = false, py::arg("base_dir") = "")
      .def_property_readonly(
          "subsystems", [](const Distributed& d) { return subsystemNames(d.engine()); },
          "the split's subsystem names")
      .def_property_readonly(
          "backends",
          [](const Distributed& d) {
            std::vector<std::string> names;
            for (const auto& s : d.setup().split.subsystems) names.push_back(s.backend);
            return names;
          },
          "each subsystem's backend")
      .def(
          "solve", [](Distributed& d, const std::optional<OcpTrajectory>& w) { return run(d, w, false); },
          py::arg("start") = py::none(),
          "ADMM iterations from start (default: the standing guess) until converged, failed or at the "
          "split's max_iterations, the GIL released; returns (report dict, consensus Trajectory).")
      .def(
          "iterate", [](Distributed& d, const std::optional<OcpTrajectory>& w) { return run(d, w, true); },
          py::arg("start") = py::none(),
          "One ADMM iteration from start; returns (report dict, consensus Trajectory).")
      .def(
          "local_plan", [](const Distributed& d, int i) { return localPlan(d.engine(), i); },
          py::arg("subsystem"), "Subsystem i's own iterate (a Trajectory copy).");
}

}  // namespace dwmpc::python
