#include "compare_command.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/solver/solver_registry.hpp>
#include <dwmpc/util/strings.hpp>
#include <filesystem>
#include <fstream>
#include <memory>

#include "plot_script.hpp"
#include "progress_bar.hpp"
#include "solver_setup.hpp"

namespace dwmpc::app {

namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::string suite;
  std::string out;
  std::vector<std::string> plugin_path;
  bool plots = true;
};

struct Row {
  std::string problem, backend, status, note;
  int iterations = 0;
  double cost = 0, violation = 0, median_ms = 0, total_s = 0;
  std::vector<double> cost_history, violation_history;
};

Row runCase(const SuiteCase& c, const std::string& backend, const SolverRegistry& registry) {
  Row row;
  row.problem = fs::path(c.problem).stem().string() + (c.nodes ? " (N=" + std::to_string(c.nodes) + ")" : "");
  row.backend = backend;
  try {
    ProblemConfig config = loadProblemConfig(c.problem);
    if (c.nodes) config.dt.assign(c.nodes, config.dt.front());
    BuiltProblem b = buildProblem(config);
    const auto it = c.options.find(backend);
    SolverHandle solver = makeSolver(registry, backend, config, it == c.options.end() ? nullptr : &it->second,
                                     c.suite_file + ": case.options." + backend);
    solver->setup(*b.ocp);
    OcpTrajectory w = b.initial_guess;
    const SolverStatus status = solver->solve(w);
    const SolverStatistics& s = solver->statistics();
    row.status = toString(status);
    row.iterations = s.iterations;
    row.cost = s.cost;
    row.violation = s.violation;
    row.median_ms = 1e3 * median(s.iteration_seconds);
    row.total_s = s.total_seconds;
    row.cost_history = s.cost_history;
    row.violation_history = s.violation_history;
  } catch (const std::exception& e) {
    // A backend that cannot take the problem is a result too: record it and go on.
    row.status = "failed";
    row.note = e.what();
  }
  return row;
}

void writeResults(const std::string& out, const std::string& name, const std::vector<Row>& rows) {
  std::ofstream csv(out + "/results.csv");
  csv << "problem,backend,status,iterations,cost,violation,median_iteration_ms,total_s,note\n";
  for (const auto& r : rows) {
    char buf[512];
    std::snprintf(buf, sizeof(buf), "%s,%s,%s,%d,%.12e,%.3e,%.4f,%.4f,", r.problem.c_str(), r.backend.c_str(),
                  r.status.c_str(), r.iterations, r.cost, r.violation, r.median_ms, r.total_s);
    csv << buf << csvField(r.note) << "\n";
  }
  std::ofstream hist(out + "/history.csv");
  hist << "problem,backend,iteration,cost,violation\n";
  for (const auto& r : rows)
    for (std::size_t i = 0; i < r.cost_history.size(); ++i)
      hist << r.problem << "," << r.backend << "," << i << "," << r.cost_history[i] << ","
           << (i < r.violation_history.size() ? r.violation_history[i] : 0.0) << "\n";

  std::ofstream md(out + "/results.md");
  md << "# Suite " << name << "\n\n"
     << "| problem | backend | status | iterations | final cost | max violation | median ms / iteration | "
        "total s |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& r : rows) {
    char buf[512];
    std::snprintf(buf, sizeof(buf), "| %s | %s | %s | %d | %.10e | %.2e | %.3f | %.3f |\n", r.problem.c_str(),
                  r.backend.c_str(), r.status.c_str(), r.iterations, r.cost, r.violation, r.median_ms,
                  r.total_s);
    md << buf;
  }
  md << "\n";
  // Time ratios against Ipopt and cost agreement, per problem.
  for (const auto& r : rows) {
    if (r.backend == "ipopt") continue;
    for (const auto& ref : rows) {
      if (ref.problem != r.problem || ref.backend != "ipopt" || r.status != "converged" ||
          ref.status != "converged")
        continue;
      char buf[256];
      std::snprintf(buf, sizeof(buf), "- %s: time %s / ipopt = %.3f; relative cost difference %.2e\n",
                    r.problem.c_str(), r.backend.c_str(), r.total_s / ref.total_s,
                    std::abs(r.cost - ref.cost) / std::max(std::abs(ref.cost), 1e-300));
      md << buf;
    }
  }
  for (const auto& r : rows)
    if (!r.note.empty()) md << "- " << r.problem << " / " << r.backend << ": " << r.note << "\n";
}

int runCompare(const CompareArgs& a) {
  const SuiteConfig suite = loadSuiteConfig(a.suite);
  const std::string out = a.out.empty() ? "out/" + suite.name : a.out;
  fs::create_directories(out);
  SolverRegistry registry;
  for (const auto& d : a.plugin_path) registry.addSearchPath(d);
  int total = 0, done = 0;
  for (const auto& c : suite.cases) total += static_cast<int>(c.backends.size());
  std::vector<Row> rows;
  for (const auto& c : suite.cases) {
    for (const auto& backend : c.backends) {
      std::printf("%s  %s / %s ...\n", progressBar(done + 1, total, 20).c_str(),
                  fs::path(c.problem).stem().c_str(), backend.c_str());
      std::fflush(stdout);
      rows.push_back(runCase(c, backend, registry));
      ++done;
      const Row& r = rows.back();
      std::printf("      %s, %d iterations, cost %.8e, violation %.1e, %.3f s%s%s\n", r.status.c_str(),
                  r.iterations, r.cost, r.violation, r.total_s, r.note.empty() ? "" : ": ", r.note.c_str());
    }
  }
  writeResults(out, suite.name, rows);
  std::printf("wrote %s/results.csv, results.md, history.csv\n", out.c_str());
  if (a.plots) {
    if (runPlotScript("plot_suite.py", out))
      std::printf("wrote %s/time_per_backend.png, cost_vs_iteration.png, violation_vs_iteration.png\n",
                  out.c_str());
  }
  // Failures are results of a comparison, not of the command: they are in the tables.
  const auto converged =
      std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.status == "converged"; });
  std::printf("%ld of %zu cases converged\n", static_cast<long>(converged), rows.size());
  return 0;
}

}  // namespace

void addCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare",
                                     "Run a solver comparison suite: every case on every backend, "
                                     "tables (CSV, Markdown) and plots (PNG)");
  cmd->add_option("--suite", args->suite, "Suite file (configs/suites/*.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Output directory (default: out/<suite name>)");
  cmd->add_option("--plugin-path", args->plugin_path, "Extra directories to search for backend plugins");
  cmd->add_flag("!--no-plots", args->plots, "Skip the PNG plots");
  cmd->callback([args] {
    const int code = runCompare(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace dwmpc::app
