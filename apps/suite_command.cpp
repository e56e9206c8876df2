#include "suite_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dwmpc/util/strings.hpp>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli_checks.hpp"
#include "closed_loop.hpp"
#include "plot_script.hpp"
#include "progress_bar.hpp"
#include "solver_setup.hpp"
#include "summary_lines.hpp"

namespace dwmpc::app {

namespace {

namespace fs = std::filesystem;

struct SuiteArgs {
  std::string scenario, split, baseline, out = "suite_out";
  int runs = 100;
  unsigned seed = 1;
  double duration = -1;
  bool plots = true;
  std::vector<std::string> plugin_path;
};

struct SplitSummary {
  std::string label, split;
  int runs = 0, falls = 0;
  std::vector<double> mean_velocity, velocity_error, slowest_ms, wall_ms, residual;
  std::vector<double> end_effector_error;           // per run without a fall, when the problem has a path
  std::vector<double> max_pitch, upright_distance;  // per run, stand-up scenarios
  int stood_and_walked = 0;           // stand-up runs without a fall that reached both marks below
  int ticks = 0;                      // over the runs
  int deadline_misses = 0;            // ticks whose wall time passed the MPC period, over the runs
  NodeResidualProfile node_residual;  // over the runs' ticks
  std::size_t subsystems = 0;
  int healthy = 0, on_time = 0;                                             // runs
  double worst_at_limit = 0.0, worst_overrun = 0.0, worst_reversals = 0.0;  // over runs and joints
  std::string worst_at_limit_joint, worst_overrun_joint, worst_reversals_joint;
  int failed_ticks = 0, runs_failing_at_end = 0;
  std::vector<std::string> unhealthy;  // "seed N: what was wrong"
};

/// The run's worst joint by each health measure, into the MPC's summary.
void addJointHealth(SplitSummary& s, const ClosedLoopResult& r) {
  auto keep = [](double value, const std::string& joint, double& worst, std::string& worst_joint) {
    if (worst_joint.empty() || value > worst) {
      worst = value;
      worst_joint = joint;
    }
  };
  for (const JointHealth& j : r.joints) {
    keep(j.at_limit_share, j.name, s.worst_at_limit, s.worst_at_limit_joint);
    if (j.max_velocity_overrun > 0.0)
      keep(j.max_velocity_overrun, j.name, s.worst_overrun, s.worst_overrun_joint);
    keep(j.reversals_per_second, j.name, s.worst_reversals, s.worst_reversals_joint);
  }
}

double worstOf(const ClosedLoopResult& r, double JointHealth::*measure) {
  double w = 0.0;
  for (const JointHealth& j : r.joints) w = std::max(w, j.*measure);
  return w;
}

// The stand-up's acceptance marks (issue: "pitch >= 1.3 rad and >= 0.5 m walked").
constexpr double kStoodPitch = 1.3;      // [rad]
constexpr double kWalkedDistance = 0.5;  // [m] upright

/// One run into its MPC's summary, runs.csv and ticks.csv.
void addRun(SplitSummary& s, const ClosedLoopResult& res, unsigned seed, double mpc_rate,
            std::ostream& runs_csv, std::ostream& ticks_csv) {
  ++s.runs;
  s.falls += res.fell;
  if (!res.fell) {
    s.mean_velocity.push_back(res.mean_forward_velocity);
    s.velocity_error.push_back(res.velocity_rms_error);
    if (!std::isnan(res.end_effector_rms_error)) s.end_effector_error.push_back(res.end_effector_rms_error);
  }
  if (!std::isnan(res.max_pitch)) {
    s.max_pitch.push_back(res.max_pitch);
    s.upright_distance.push_back(res.upright_distance);
    s.stood_and_walked +=
        !res.fell && res.max_pitch >= kStoodPitch && res.upright_distance >= kWalkedDistance;
  }
  s.slowest_ms.insert(s.slowest_ms.end(), res.slowest_ms.begin(), res.slowest_ms.end());
  s.wall_ms.insert(s.wall_ms.end(), res.wall_ms.begin(), res.wall_ms.end());
  s.residual.insert(s.residual.end(), res.residual.begin(), res.residual.end());
  s.subsystems = res.subsystems.size();
  s.node_residual.add(res.node_residual);
  runs_csv << s.label << ',' << seed << ',' << res.fell << ',' << res.fell_at << ','
           << res.mean_forward_velocity << ',' << res.velocity_rms_error << ','
           << quantile(res.slowest_ms, 0.5) << ',' << quantile(res.wall_ms, 0.5) << ','
           << quantile(res.residual, 0.5) << ',' << res.failed_ticks << ',' << res.end_effector_rms_error
           << ',' << res.max_pitch << ',' << res.upright_distance << ',' << res.lifted_touchdowns << ','
           << res.deadline_misses << ',' << res.verdict.healthy << ',' << res.verdict.on_time << ','
           << worstOf(res, &JointHealth::at_limit_share) << ','
           << std::max(0.0, worstOf(res, &JointHealth::max_velocity_overrun)) << ','
           << worstOf(res, &JointHealth::reversals_per_second) << ',' << csvField(res.verdict.text()) << '\n';
  s.healthy += res.verdict.healthy;
  s.on_time += res.verdict.on_time;
  s.failed_ticks += res.failed_ticks;
  s.runs_failing_at_end += res.failed_at_end;
  addJointHealth(s, res);
  if (!res.verdict.healthy)
    s.unhealthy.push_back("seed " + std::to_string(seed) + ": " + res.verdict.problems);
  s.ticks += res.ticks;
  s.deadline_misses += res.deadline_misses;
  for (std::size_t t = 0; t < res.slowest_ms.size(); ++t)
    ticks_csv << s.label << ',' << seed << ',' << t + 1 << ',' << (t + 1) / mpc_rate << ','
              << res.slowest_ms[t] << ',' << res.wall_ms[t] << ',' << res.residual[t] << '\n';
}

/// summary.md's tables (and the same lines on stdout): per MPC the run figures, health,
/// the unhealthy runs and the stand-up's marks.
void writeTables(std::ostream& md, const std::vector<SplitSummary>& splits, const SuiteArgs& a) {
  auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x;
    return v.empty() ? NAN : m / v.size();
  };
  md << "# " << fs::path(a.scenario).filename().string() << ": " << a.runs << " seeded runs\n\n"
     << "| MPC | split | runs without a fall | mean forward velocity [m/s] | velocity rms error [m/s] | "
        "solve "
        "median [ms] | solve p95 [ms] | wall median [ms] | ticks over the deadline | residual median | "
        "end-effector rms error, mean / worst run [m] |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& s : splits) {
    char line[600];
    char ee[64] = "-";
    if (!s.end_effector_error.empty())
      std::snprintf(ee, sizeof(ee), "%.4f / %.4f", mean(s.end_effector_error),
                    quantile(s.end_effector_error, 1.0));
    std::snprintf(line, sizeof(line), "| %s | %s | %d / %d | %s | %s | %s | %s | %s | %d / %d | %s | %s |\n",
                  s.label.c_str(), fs::path(s.split).filename().c_str(), s.runs - s.falls, s.runs,
                  figure(mean(s.mean_velocity)).c_str(), figure(mean(s.velocity_error)).c_str(),
                  figure(quantile(s.slowest_ms, 0.5), "%.2f").c_str(),
                  figure(quantile(s.slowest_ms, 0.95), "%.2f").c_str(),
                  figure(quantile(s.wall_ms, 0.5), "%.2f").c_str(), s.deadline_misses, s.ticks,
                  figure(quantile(s.residual, 0.5), "%.2e").c_str(), ee);
    md << line;
    std::printf("%s", line);
  }
  md << "\nHealth (a run is healthy when it did not fall, no joint was at its torque limit in more than "
     << 100 * HealthLimits::kMaxAtLimitShare
     << " % of samples, none passed its velocity limit, none chattered "
     << "(more than " << HealthLimits::kMaxReversalsPerSecond
     << " torque reversals per second), no solver tick "
     << "failed and, for a split, the consensus residual median is at most "
     << HealthLimits::kMaxResidualMedian << "; on time: at most " << 100 * HealthLimits::kMaxLateShare
     << " % of ticks past the deadline):\n\n"
     << "| MPC | healthy runs | on-time runs | worst torque-limit share (joint) | worst velocity overrun "
        "[rad/s] "
        "(joint) | most torque reversals [1/s] (joint) | failed ticks (runs failing in their last second) |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& s : splits) {
    char line[600];
    std::snprintf(line, sizeof(line),
                  "| %s | %d / %d | %d / %d | %.1f %% (%s) | %.3f (%s) | %.0f (%s) | %d (%d) |\n",
                  s.label.c_str(), s.healthy, s.runs, s.on_time, s.runs, 100.0 * s.worst_at_limit,
                  s.worst_at_limit_joint.c_str(), s.worst_overrun,
                  s.worst_overrun_joint.empty() ? "none" : s.worst_overrun_joint.c_str(), s.worst_reversals,
                  s.worst_reversals_joint.c_str(), s.failed_ticks, s.runs_failing_at_end);
    md << line;
    std::printf("health %s", line);
  }
  for (const auto& s : splits)
    for (std::size_t k = 0; k < s.unhealthy.size() && k < 10; ++k) {
      md << (k == 0 ? "\nUnhealthy runs, " + s.label + ":\n\n" : std::string()) << "- " << s.unhealthy[k]
         << "\n";
      std::printf("unhealthy %s %s\n", s.label.c_str(), s.unhealthy[k].c_str());
    }
  for (const auto& s : splits) {
    if (s.max_pitch.empty()) continue;
    char line[300];
    std::snprintf(
        line, sizeof(line),
        "stand-up, %s: %d / %d runs stood (pitch >= %.1f rad) and walked >= %.1f m upright without a "
        "fall; max pitch median %.3f rad, upright distance median %.3f m\n",
        s.label.c_str(), s.stood_and_walked, s.runs, kStoodPitch, kWalkedDistance, quantile(s.max_pitch, 0.5),
        quantile(s.upright_distance, 0.5));
    md << "\n" << line;
    std::printf("%s", line);
  }
}

/// summary.md's solve-time ratio with what the times mean, and where along the horizon a
/// split's subsystems disagree (residual_by_node.csv).
void writeTimesAndResidual(std::ostream& md, const std::vector<SplitSummary>& splits, const SuiteArgs& a,
                           double mpc_rate) {
  const double ratio = quantile(splits[1].slowest_ms, 0.5) / quantile(splits[0].slowest_ms, 0.5);
  char ratio_text[32];
  std::snprintf(ratio_text, sizeof ratio_text, "%.2f", ratio);
  md << "\nMedian solve time, centralised / distributed (slowest subsystem): " << ratio_text << "\n"
     << "\nSolve time: per MPC tick, the CPU time of the slowest subsystem's local solves (what "
        "it costs on a core of its own). Wall: the tick's wall clock on this machine ("
     << std::thread::hardware_concurrency()
     << " cores), exchange and dual update included. Where the CPUs share physical cores (as "
        "virtual CPUs can), the distributed solves, which run side by side, take longer than "
        "on independent cores; the centralised solve runs alone. Deadline: the MPC period ("
     << 1e3 / mpc_rate
     << " ms): a tick's plan is due by the next tick; the simulation waits for every plan, so a tick "
        "over it (wall time) would have arrived late in real time on this machine.\n";
  std::printf("median solve time centralised / distributed (slowest subsystem): %.2f\n", ratio);
  // Where along the horizon the split's subsystems disagree (the centralised MPC has no
  // consensus): the rms over all ticks of each node's residual.
  std::vector<std::string> node_labels;
  std::vector<const NodeResidualProfile*> node_profiles;
  for (const auto& s : splits) {
    if (s.subsystems < 2 || s.node_residual.ticks == 0) continue;
    node_labels.push_back(s.label);
    node_profiles.push_back(&s.node_residual);
    char line[200];
    std::snprintf(line, sizeof(line),
                  "residual along the horizon, %s: its last fifth holds %.0f %% of the squared residual "
                  "(residual_by_node.csv)\n",
                  s.label.c_str(), 100.0 * s.node_residual.tailShare(0.2));
    md << "\n" << line;
    std::printf("%s", line);
  }
  if (!node_labels.empty())
    writeNodeResidualCsv((fs::path(a.out) / "residual_by_node.csv").string(), node_labels, node_profiles);
}

int runSuite(const SuiteArgs& a) {
  const ScenarioConfig sc = loadScenarioConfig(a.scenario);
  fs::create_directories(a.out);
  std::vector<SplitSummary> splits(2);
  splits[0].label = "distributed";
  splits[0].split = a.split.empty() ? sc.split : a.split;
  splits[1].label = "centralised";
  splits[1].split = a.baseline;
  std::ofstream runs_csv(fs::path(a.out) / "runs.csv"), ticks_csv(fs::path(a.out) / "ticks.csv");
  runs_csv
      << "mpc,seed,fell,fell_at,mean_forward_velocity,velocity_rms_error,median_slowest_ms,median_wall_ms,"
         "median_residual,failed_ticks,end_effector_rms_error,max_pitch,upright_distance,lifted_touchdowns,"
         "deadline_misses,healthy,on_time,worst_at_limit_share,worst_velocity_overrun,worst_reversals_per_"
         "second,"
         "verdict\n";
  ticks_csv << "mpc,seed,tick,time,slowest_ms,wall_ms,residual\n";
  const int total = 2 * a.runs;
  int done = 0;
  ProgressPrinter progress(total);
  for (int r = 0; r < a.runs; ++r) {
    const unsigned seed = a.seed + static_cast<unsigned>(r);
    for (auto& s : splits) {
      ClosedLoopOptions o;
      o.split = s.split;
      o.duration = a.duration;
      o.seed = seed;
      o.plugin_path = a.plugin_path;
      if (r == 0) o.log_csv = (fs::path(a.out) / ("log_" + s.label + ".csv")).string();
      const ClosedLoopResult res = runClosedLoop(sc, o);
      addRun(s, res, seed, sc.mpc_rate, runs_csv, ticks_csv);
      ++done;
      progress.update(done, "seed " + std::to_string(seed) + " " + s.label + ": " +
                                (res.fell              ? "fell"
                                 : res.verdict.healthy ? "healthy"
                                                       : "unhealthy"));
    }
  }
  progress.finish();
  runs_csv.close();
  ticks_csv.close();

  std::ofstream md(fs::path(a.out) / "summary.md");
  writeTables(md, splits, a);
  writeTimesAndResidual(md, splits, a, sc.mpc_rate);
  md.close();
  std::printf(
      "wrote %s/summary.md, runs.csv, ticks.csv, residual_by_node.csv, log_distributed.csv, "
      "log_centralised.csv\n",
      a.out.c_str());
  if (a.plots && runPlotScript("plot_closed_loop.py", a.out))
    std::printf(
        "wrote %s/solve_time_histogram.png, residual_over_time.png, residual_along_horizon.png, "
        "phase_plots.png\n",
        a.out.c_str());
  return 0;
}

}  // namespace

void addSuiteCommand(CLI::App& app) {
  auto args = std::make_shared<SuiteArgs>();
  CLI::App* cmd = app.add_subcommand(
      "suite",
      "Seeded Monte Carlo of a closed-loop scenario: the scenario's (distributed) split against the "
      "centralised MPC, summary table and PNG figures");
  cmd->add_option("--scenario", args->scenario, "Scenario file (configs/scenarios/*.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--split", args->split, "Split of the distributed MPC (default: the scenario's)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--baseline", args->baseline, "Split of the centralised MPC")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--runs", args->runs, "Seeds per MPC")->check(integerIn(1, 100000))->capture_default_str();
  cmd->add_option("--seed", args->seed, "First seed")->capture_default_str();
  cmd->add_option("--duration", args->duration, "Simulated seconds per run (default: the scenario's)")
      ->check(finiteIn(kMinScenarioDuration, kMaxScenarioDuration, "seconds"));
  cmd->add_option("--out", args->out,
                  "Output directory (summary.md, runs.csv, ticks.csv, residual_by_node.csv, logs, PNGs)")
      ->capture_default_str();
  cmd->add_option("--plugin-path", args->plugin_path, "Extra directories to search for backend plugins");
  cmd->add_flag("!--no-plots", args->plots, "Skip the PNG figures");
  cmd->callback([args] { runSuite(*args); });
}

}  // namespace dwmpc::app
