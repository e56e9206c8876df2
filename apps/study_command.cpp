#include "study_command.hpp"

#include <cmath>
#include <cstdio>
#include <dwmpc/algorithms/kinematics.hpp>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/ocp/trajectory_deviation.hpp>
#include <dwmpc/subsystems/distributed_problem.hpp>
#include <dwmpc/util/strings.hpp>
#include <filesystem>
#include <fstream>
#include <random>

#include "cli_checks.hpp"
#include "plot_script.hpp"
#include "progress_bar.hpp"
#include "push_study_command.hpp"
#include "solver_setup.hpp"
#include "summary_lines.hpp"

namespace dwmpc::app {

namespace {

namespace fs = std::filesystem;

struct StudyArgs {
  std::string problem, split, out = "study_convergence";
  std::vector<std::string> plugin_path;
  int runs = 100, iterations = 30, within = 20;
  unsigned seed = 1;
  double state_noise = 0.3;  // scales the perturbations below
  double max_base_deviation = 5e-3, max_joint_deviation = 0.02;
  bool plots = true;
  bool exchange_sensitivities = false;  // over the split file's setting
};

/// A perturbed measured state that a robot standing on its feet could have: base pose,
/// joints and velocities perturbed (standard deviations 1 cm, 0.03 rad, 0.03 rad; 0.05 m/s,
/// 0.1 rad/s, 0.2 rad/s; times scale), then the joints corrected (least squares) so that
/// the feet stay where they were and do not move: stance feet that float or slide would
/// make the problem infeasible, not harder.
void perturbState(const RobotModel& m, const std::vector<int>& feet, std::mt19937& rng, double scale, VecX& q,
                  VecX& v) {
  std::normal_distribution<double> n(0.0, 1.0);
  RobotData data(m);
  forwardKinematics(m, data, q);
  std::vector<Vec3> target;
  for (int f : feet) target.push_back(framePlacement(m, data, f).p);
  VecX dq = VecX::Zero(m.nv);
  for (int i = 0; i < m.nv; ++i) {
    const bool base = i < m.nbase_v;
    dq[i] = scale * n(rng) * (base ? (i < 3 ? 0.01 : 0.03) : 0.03);
    v[i] += scale * n(rng) * (base ? (i < 3 ? 0.05 : 0.1) : 0.2);
  }
  q = m.integrate(q, dq);
  const int nf = static_cast<int>(feet.size());
  MatX J(6, m.nv), Jf(3 * nf, m.nv);
  VecX r(3 * nf);
  for (int it = 0; it < 20; ++it) {
    forwardKinematics(m, data, q);
    for (int c = 0; c < nf; ++c) {
      frameJacobian(m, data, feet[c], J);
      Jf.middleRows(3 * c, 3) = J.topRows(3);
      r.segment<3>(3 * c) = framePlacement(m, data, feet[c]).p - target[c];
    }
    const MatX Jj = Jf.rightCols(m.nj);
    VecX step = VecX::Zero(m.nv);
    step.tail(m.nj) = -Jj.completeOrthogonalDecomposition().solve(r);
    q = m.integrate(q, step);
    if (r.norm() < 1e-12) break;
  }
  // Feet at rest: remove the joint-rate part that moves them.
  forwardKinematics(m, data, q);
  for (int c = 0; c < nf; ++c) {
    frameJacobian(m, data, feet[c], J);
    Jf.middleRows(3 * c, 3) = J.topRows(3);
  }
  const VecX foot_velocity = Jf * v;
  v.tail(m.nj) -= Jf.rightCols(m.nj).completeOrthogonalDecomposition().solve(foot_velocity);
}

/// The warm start: the nominal solution moved by the same state perturbation at every node
/// (so that it starts at the new measured state, as a shifted MPC solution would), with
/// joint noise of 0.01 rad along the horizon and forces off by 5 % (times scale).
OcpTrajectory perturbedWarmStart(const RobotModel& m, const OcpTrajectory& nominal, const VecX& q0,
                                 const VecX& v0, std::mt19937& rng, double scale) {
  std::normal_distribution<double> n(0.0, 1.0);
  OcpTrajectory w = nominal;
  const VecX dq = m.difference(nominal.q[0], q0), dv = v0 - nominal.v[0];
  for (std::size_t k = 0; k < w.q.size(); ++k) {
    w.q[k] = m.integrate(nominal.q[k], dq);
    w.v[k] += dv;
    if (k > 0)
      for (int j = 0; j < m.nj; ++j) w.q[k][m.nbase_q + j] += scale * 0.01 * n(rng);
  }
  w.q[0] = q0;
  w.v[0] = v0;
  for (auto& l : w.lambda) l *= 1.0 + scale * 0.05 * n(rng);
  return w;
}

struct RunResult {
  std::vector<double> residual, slowest_ms, wall_ms;
  std::vector<double> violation;  // worst local constraint violation, at each step's linearisation point
  int converged_at = -1;          // first iteration (1-based) with ||r|| < tol and feasible local iterates
  int residual_at = -1;           // first iteration with ||r|| < tol (the paper's stopping criterion)
  double base_dev = NAN, joint_dev = NAN;
  int joint_dev_node = -1;  // where along the horizon the joints differ most
  std::string status;
};

/// A run's ADMM iterations: each one's residual, times and worst local violation, and
/// when the residual (and the local violation) first met its tolerance.
void iterateRun(ConsensusEngine& engine, int iterations, double tol, double viol_tol, RunResult& res) {
  res.status = "max iterations";
  for (int it = 0; it < iterations; ++it) {
    const ConsensusReport rep = engine.iterate();
    const ConsensusIteration& rec = rep.history.front();
    res.residual.push_back(rec.residual);
    res.slowest_ms.push_back(1e3 * rec.slowest_seconds);
    res.wall_ms.push_back(1e3 * rec.wall_seconds);
    res.violation.push_back(rec.worstViolation());
    if (rep.status == ConsensusStatus::SubsystemFailed) {
      res.status = "failed: " + rep.failure;
      break;
    }
    if (res.residual_at < 0 && rec.residual < tol) res.residual_at = it + 1;
    if (res.converged_at < 0 && rec.residual < tol && rec.worstViolation() <= viol_tol)
      res.converged_at = it + 1;
  }
}

/// The centralised reference of a run, wc, after its solve from the perturbed start
/// returned `first`: when that failed, again from the distributed result, then by ipopt.
SolverStatus referenceSolve(SolverStatus first, SubsystemSolver& central, const SolverRegistry& registry,
                            const ProblemConfig& config, OcpProblem& ocp, const ConsensusEngine& engine,
                            const OcpTrajectory& central_start, OcpTrajectory& wc, RunResult& res) {
  SolverStatus sc_final = first;
  if (isFailure(first)) {
    // The centralised solve failed from the perturbed start (its line search, at times):
    // the distributed result is a nearby start for the same optimum.
    central.resetWarmStart();
    wc = engine.trajectory();
    sc_final = central.solve(wc);
  }
  if (isFailure(sc_final) && config.backend != "ipopt") {
    // Another backend on the same problem, from the perturbed start: the reference is the
    // optimum, whichever solver finds it.
    try {
      SolverHandle other = registry.create("ipopt");
      other->setup(ocp);
      wc = central_start;
      sc_final = other->solve(wc);
      if (!isFailure(sc_final)) res.status += " (centralised reference by ipopt)";
    } catch (const std::exception&) {
      // no ipopt plugin: the run stays without a reference
    }
  }
  return sc_final;
}

/// summary.csv's rows: per iteration the mean, std, min and max residual over the runs;
/// returns the mean at iteration `within`.
double writeIterationSummary(std::ostream& summary, const std::vector<RunResult>& results, int iterations,
                             int within) {
  double mean_within = NAN;
  for (int i = 0; i < iterations; ++i) {
    double sum = 0, sq = 0, lo = INFINITY, hi = 0;
    int n = 0;
    for (const auto& x : results) {
      if (i >= static_cast<int>(x.residual.size()) || !std::isfinite(x.residual[i])) continue;
      sum += x.residual[i];
      sq += x.residual[i] * x.residual[i];
      lo = std::min(lo, x.residual[i]);
      hi = std::max(hi, x.residual[i]);
      ++n;
    }
    if (!n) continue;
    const double mean = sum / n, var = std::max(0.0, sq / n - mean * mean);
    summary << i + 1 << ',' << mean << ',' << std::sqrt(var) << ',' << lo << ',' << hi << ',' << n << '\n';
    if (i + 1 == within) mean_within = mean;
  }
  return mean_within;
}

/// residuals.csv, runs.csv, summary.csv and summary.md (its headline printed too), and the plot.
void writeStudyFiles(const StudyArgs& a, const std::vector<RunResult>& results, double tol, double viol_tol,
                     int nominal_iterations) {
  // Tables.
  fs::create_directories(a.out);
  std::ofstream per_it(fs::path(a.out) / "residuals.csv"), runs(fs::path(a.out) / "runs.csv"),
      summary(fs::path(a.out) / "summary.csv");
  per_it << "run,iteration,residual,slowest_subsystem_ms,wall_ms,local_violation\n";
  runs << "run,status,converged_at,residual_below_tolerance_at,final_residual,max_base_position_deviation_m,"
          "max_joint_deviation_rad,max_joint_deviation_node\n";
  summary << "iteration,mean,std,min,max,runs\n";
  int ok = 0, residual_ok = 0, matching = 0, with_reference = 0;
  double worst_base = 0.0, worst_joint = 0.0;
  for (std::size_t r = 0; r < results.size(); ++r) {
    const RunResult& x = results[r];
    for (std::size_t i = 0; i < x.residual.size(); ++i)
      per_it << r << ',' << i + 1 << ',' << x.residual[i] << ',' << x.slowest_ms[i] << ',' << x.wall_ms[i]
             << ',' << x.violation[i] << '\n';
    runs << r << ',' << csvField(x.status) << ',' << x.converged_at << ',' << x.residual_at << ','
         << (x.residual.empty() ? NAN : x.residual.back()) << ',' << x.base_dev << ',' << x.joint_dev << ','
         << x.joint_dev_node << '\n';
    const bool matches = x.base_dev <= a.max_base_deviation && x.joint_dev <= a.max_joint_deviation;
    if (x.converged_at > 0 && x.converged_at <= a.within && matches) ++ok;
    if (x.residual_at > 0 && x.residual_at <= a.within) ++residual_ok;
    if (std::isfinite(x.joint_dev)) ++with_reference;
    if (matches) ++matching;
    if (std::isfinite(x.base_dev)) worst_base = std::max(worst_base, x.base_dev);
    if (std::isfinite(x.joint_dev)) worst_joint = std::max(worst_joint, x.joint_dev);
  }
  const double mean_within = writeIterationSummary(summary, results, a.iterations, a.within);
  per_it.close();
  runs.close();
  summary.close();
  // The headline figures: printed, and kept in summary.md for `dwmpc report`.
  SummaryLines headline;
  headline.add("mean ||r||_2 at iteration %d: %.3e (tolerance %.1e)", a.within, mean_within, tol);
  headline.add("runs with ||r||_2 < %.1e within %d iterations: %d of %d", tol, a.within, residual_ok, a.runs);
  headline.add(
      "runs matching the centralised solution (base <= %.0f mm, joints <= %.3f rad) after %d iterations: %d "
      "of the %d with a centralised reference (its solve failed in %d)",
      1e3 * a.max_base_deviation, a.max_joint_deviation, a.iterations, matching, with_reference,
      a.runs - with_reference);
  headline.add(
      "runs converged within %d iterations (also every local iterate feasible to %.0e) and matching "
      "the centralised solution (base <= %.0f mm, joints <= %.3f rad): %d of %d",
      a.within, viol_tol, 1e3 * a.max_base_deviation, a.max_joint_deviation, ok, a.runs);
  std::vector<double> violation_within;  // each run's worst local violation at iteration `within`
  for (const RunResult& x : results)
    if (static_cast<int>(x.violation.size()) >= a.within)
      violation_within.push_back(x.violation[a.within - 1]);
  if (!violation_within.empty())
    headline.add(
        "worst local constraint violation at iteration %d (linearisation point): median %.2e, largest %.2e",
        a.within, quantile(violation_within, 0.5), quantile(violation_within, 1.0));
  headline.add("largest deviation from the centralised solution: base position %.2e m, joints %.2e rad",
               worst_base, worst_joint);
  headline.print();
  std::ofstream md(fs::path(a.out) / "summary.md");
  md << "# study convergence: " << fs::path(a.split).filename().string() << " on "
     << fs::path(a.problem).filename().string() << ", " << a.runs << " runs x " << a.iterations
     << " iterations\n\n"
     << "Nominal distributed solution: ||r|| below " << 0.01 * tol << " after " << nominal_iterations + 1
     << " iterations. Per iteration: residuals.csv (every run), summary.csv (mean, std, min, max); per run: "
        "runs.csv.\n\n";
  headline.writeMarkdown(md);
  md.close();
  std::printf("wrote %s/residuals.csv, runs.csv, summary.csv, summary.md\n", a.out.c_str());
  if (a.plots && runPlotScript("plot_convergence.py", a.out))
    std::printf("wrote %s/residual_convergence.png\n", a.out.c_str());
}

/// The engine from `start` until the residual is below `residual` (at most `limit`
/// iterations): the iteration it stopped at, or -1 (printed) when a subsystem failed.
int iterateToNominal(ConsensusEngine& engine, const OcpTrajectory& start, int limit, double residual) {
  engine.setTrajectory(start);
  int iterations = 0;
  for (; iterations < limit; ++iterations) {
    const ConsensusReport rep = engine.iterate();
    if (rep.status == ConsensusStatus::SubsystemFailed) {
      std::fprintf(stderr, "error: the nominal distributed solve failed: %s\n", rep.failure.c_str());
      return -1;
    }
    if (rep.history.front().residual < residual) break;
  }
  return iterations;
}

int runConvergence(const StudyArgs& a) {
  if (a.within > a.iterations)
    throw CLI::ValidationError("--within", "expected at most --iterations (" + std::to_string(a.iterations) +
                                               "): a run cannot converge within " + std::to_string(a.within) +
                                               " iterations when it runs " + std::to_string(a.iterations));
  // Braces: the problem file is read before the split file, whose errors come second.
  RegisteredDistributedSetup command{loadProblemConfig(a.problem), loadSplitConfig(a.split), a.plugin_path,
                                     exchangeSensitivitiesWhenAsked(a.exchange_sensitivities)};
  const SolverRegistry& registry = command.registry;
  DistributedSetup& setup = command.setup;
  const ProblemConfig& config = setup.config;
  BuiltProblem& built = setup.built;
  const RobotModel& m = *built.model;
  const SplitConfig& split = setup.split;

  // The nominal centralised solution: the warm starts are perturbations of it.
  SolverHandle central = makeSolver(registry, config.backend, config);
  central->setup(*built.ocp);
  OcpTrajectory nominal = built.initial_guess;
  const SolverStatus s0 = central->solve(nominal);
  if (isFailure(s0)) {
    std::fprintf(stderr, "error: the nominal centralised solve of %s failed (%s)\n", a.problem.c_str(),
                 toString(s0));
    return 1;
  }
  const VecX q_nom = built.ocp->initialConfiguration(), v_nom = built.ocp->initialVelocity();
  DistributedProblem& dist = setup.dist;
  ConsensusEngine& engine = *dist.engine;
  const double tol = split.consensus.tolerance, viol_tol = split.consensus.local_violation_tolerance;
  std::printf("study convergence: %s on %s, %d runs x %d iterations (tolerance %.1e)\n", a.split.c_str(),
              a.problem.c_str(), a.runs, a.iterations, tol);
  // The nominal distributed solution and its duals: what a receding-horizon run carries
  // from tick to tick, and what every run's warm start perturbs.
  const int nominal_iterations = iterateToNominal(engine, nominal, 50 * a.iterations, 0.01 * tol);
  if (nominal_iterations < 0) return 1;
  const OcpTrajectory nominal_distributed = engine.trajectory();
  const auto nominal_duals = engine.duals();
  const auto nominal_sensitivities = engine.sensitivities();
  std::printf("nominal distributed solution: ||r|| < %.1e after %d iterations\n", 0.01 * tol,
              nominal_iterations + 1);

  std::vector<RunResult> results;
  ProgressPrinter progress(a.runs);
  for (int r = 0; r < a.runs; ++r) {
    std::mt19937 rng(a.seed + static_cast<unsigned>(r));
    VecX q0 = q_nom, v0 = v_nom;
    perturbState(m, built.contacts, rng, a.state_noise, q0, v0);
    const OcpTrajectory warm = perturbedWarmStart(m, nominal_distributed, q0, v0, rng, a.state_noise);
    RunResult res;
    // Centralised reference for this run.
    built.ocp->setInitialState(q0, v0);
    central->resetWarmStart();
    const OcpTrajectory central_start = perturbedWarmStart(m, nominal, q0, v0, rng, 0.0);
    OcpTrajectory wc = central_start;
    const SolverStatus sc = central->solve(wc);
    // Distributed: perturbed warm start, nominal duals, cold local solvers.
    for (auto& s : dist.solvers) s->resetWarmStart();
    engine.setInitialState(q0, v0);
    engine.setTrajectory(warm);
    engine.setDuals(nominal_duals);
    engine.setSensitivities(nominal_sensitivities);
    iterateRun(engine, a.iterations, tol, viol_tol, res);
    const SolverStatus sc_final =
        referenceSolve(sc, *central, registry, config, *built.ocp, engine, central_start, wc, res);
    if (!isFailure(sc_final)) {
      const TrajectoryDeviation d = maxDeviation(m, engine.trajectory(), wc);
      res.base_dev = d.base_position;
      res.joint_dev = d.joints;
      res.joint_dev_node = d.joints_node;
    } else {
      res.status += " (centralised reference " + std::string(toString(sc_final)) + ")";
    }
    if (res.converged_at > 0 && res.status == "max iterations") res.status = "converged";
    results.push_back(res);
    char text[160];
    std::snprintf(text, sizeof text, "last: ||r|| %.2e, %s", res.residual.empty() ? NAN : res.residual.back(),
                  res.status.c_str());
    progress.update(r + 1, text);
  }
  progress.finish();

  writeStudyFiles(a, results, tol, viol_tol, nominal_iterations);
  return 0;
}

}  // namespace

void addStudyCommand(CLI::App& app) {
  CLI::App* study = app.add_subcommand("study", "Studies of the distributed solver");
  study->require_subcommand(1);
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = study->add_subcommand(
      "convergence",
      "Consensus residual against ADMM iteration over randomized initial states and warm starts (the "
      "paper's residual figure): CSV tables and a PNG with the mean and a one-sigma band");
  cmd->add_option("--problem", args->problem, "Problem file (configs/problems/*.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--split", args->split, "Split definition (configs/splits/*.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--runs", args->runs, "Randomized runs")
      ->check(integerIn(1, 100000))
      ->capture_default_str();
  cmd->add_option("--iterations", args->iterations, "ADMM iterations per run")
      ->check(integerIn(1, 10000))
      ->capture_default_str();
  cmd->add_option("--within", args->within,
                  "A run converges when ||r|| < tolerance within this many iterations")
      ->check(integerIn(1, 10000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the first run (run r uses seed + r)")->capture_default_str();
  cmd->add_option("--noise", args->state_noise, "Scale of the initial-state and warm-start perturbations")
      ->check(finiteIn(0.0, 10.0))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output directory")->capture_default_str();
  cmd->add_option("--plugin-path", args->plugin_path, "Extra directories to search for backend plugins");
  cmd->add_flag("!--no-plots", args->plots, "Skip the PNG");
  cmd->add_flag("--exchange-sensitivities", args->exchange_sensitivities,
                "Price each subsystem's effect on the others' dynamics ([consensus] "
                "exchange_sensitivities): the fixed point moves to the centralised optimum, the "
                "residual converges more slowly");
  cmd->callback([args] {
    const int code = runConvergence(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
  addPushStudy(study);
}

}  // namespace dwmpc::app
