#include "suite_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dwmpc/mpi/mpi_transport.hpp>
#include <dwmpc/util/strings.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "cli_checks.hpp"
#include "closed_loop.hpp"
#include "plot_script.hpp"
#include "progress_bar.hpp"
#include "solver_setup.hpp"
#include "suite_records.hpp"
#include "summary_lines.hpp"
#include "text_format.hpp"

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
  std::string shard;               // I/N, mpi, or empty: every run here
  std::vector<std::string> merge;  // shard files to merge instead of running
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
  bool base_consensus = false;   // ClosedLoopResult::hasBaseConsensus
  int healthy = 0, on_time = 0;  // runs
  double worst_at_limit = 0.0, worst_overrun = 0.0, worst_reversals = 0.0;  // over runs and joints
  double worst_alternation = 0.0;
  std::string worst_at_limit_joint, worst_overrun_joint, worst_reversals_joint, worst_alternation_joint;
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
    keep(static_cast<double>(j.alternating_ticks), j.name, s.worst_alternation, s.worst_alternation_joint);
  }
}

template <typename T>
T worstOf(const ClosedLoopResult& r, T JointHealth::*measure) {
  T w = 0;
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
  s.base_consensus = res.hasBaseConsensus();
  s.node_residual.add(res.node_residual);
  runs_csv << s.label << ',' << seed << ',' << res.fell << ',' << res.fell_at << ','
           << res.mean_forward_velocity << ',' << res.velocity_rms_error << ','
           << quantile(res.slowest_ms, 0.5) << ',' << quantile(res.wall_ms, 0.5) << ','
           << quantile(res.residual, 0.5) << ',' << quantile(res.force_residual, 0.5) << ','
           << res.failed_ticks << ',' << res.end_effector_rms_error << ',' << res.max_pitch << ','
           << res.upright_distance << ',' << res.lifted_touchdowns << ',' << res.max_tilt << ','
           << res.end_tilt << ',' << res.deadline_misses << ',' << res.verdict.healthy << ','
           << res.verdict.on_time << ',' << worstOf(res, &JointHealth::at_limit_share) << ','
           << std::max(0.0, worstOf(res, &JointHealth::max_velocity_overrun)) << ','
           << worstOf(res, &JointHealth::reversals_per_second) << ','
           << worstOf(res, &JointHealth::alternating_ticks) << ',' << csvField(res.verdict.text()) << '\n';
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
              << res.slowest_ms[t] << ',' << res.wall_ms[t] << ',' << res.residual[t] << ','
              << res.force_residual[t] << '\n';
}

/// The residual median, or why there is none: one subsystem, or one carrying the base.
std::string residualFigure(const SplitSummary& s) {
  if (s.subsystems < 2) return "-";
  if (!s.base_consensus) return "none (one subsystem has the base)";
  return figure(quantile(s.residual, 0.5), "%.2e");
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
    const std::string ee =
        s.end_effector_error.empty()
            ? "-"
            : formatText("%.4f / %.4f", mean(s.end_effector_error), quantile(s.end_effector_error, 1.0));
    const std::string line = formatText(
        "| %s | %s | %d / %d | %s | %s | %s | %s | %s | %d / %d | %s | %s |\n", s.label.c_str(),
        fs::path(s.split).filename().c_str(), s.runs - s.falls, s.runs, figure(mean(s.mean_velocity)).c_str(),
        figure(mean(s.velocity_error)).c_str(), figure(quantile(s.slowest_ms, 0.5), "%.2f").c_str(),
        figure(quantile(s.slowest_ms, 0.95), "%.2f").c_str(),
        figure(quantile(s.wall_ms, 0.5), "%.2f").c_str(), s.deadline_misses, s.ticks,
        residualFigure(s).c_str(), ee.c_str());
    md << line;
    std::printf("%s", line.c_str());
  }
  md << "\nHealth (a run is healthy when it did not fall, no joint was at its torque limit in more than "
     << 100 * HealthLimits::kMaxAtLimitShare << " % of samples, in the last " << HealthLimits::kQuietTail
     << " s the base's up axis stayed within " << HealthLimits::kMaxEndTilt
     << " rad of the planned one, no joint passed its velocity limit, none chattered "
     << "(more than " << HealthLimits::kMaxReversalsPerSecond
     << " torque reversals per second) and none flipped from tick to tick (its torque jumping with "
     << "alternating sign at more than " << HealthLimits::kMaxAlternatingTicks
     << " consecutive MPC ticks), no solver tick failed and, for a split, the consensus residual median is "
        "at most "
     << HealthLimits::kMaxResidualMedian << "; on time: at most " << 100 * HealthLimits::kMaxLateShare
     << " % of ticks past the deadline):\n\n"
     << "| MPC | healthy runs | on-time runs | worst torque-limit share (joint) | worst velocity overrun "
        "[rad/s] "
        "(joint) | most torque reversals [1/s] (joint) | longest tick-to-tick flip [ticks] (joint) | failed "
        "ticks (runs failing in their last second) |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& s : splits) {
    const std::string line = formatText(
        "| %s | %d / %d | %d / %d | %.1f %% (%s) | %.3f (%s) | %.0f (%s) | %.0f (%s) | %d (%d) |\n",
        s.label.c_str(), s.healthy, s.runs, s.on_time, s.runs, 100.0 * s.worst_at_limit,
        s.worst_at_limit_joint.c_str(), s.worst_overrun,
        s.worst_overrun_joint.empty() ? "none" : s.worst_overrun_joint.c_str(), s.worst_reversals,
        s.worst_reversals_joint.c_str(), s.worst_alternation, s.worst_alternation_joint.c_str(),
        s.failed_ticks, s.runs_failing_at_end);
    md << line;
    std::printf("health %s", line.c_str());
  }
  for (const auto& s : splits)
    for (std::size_t k = 0; k < s.unhealthy.size() && k < 10; ++k) {
      md << (k == 0 ? "\nUnhealthy runs, " + s.label + ":\n\n" : std::string()) << "- " << s.unhealthy[k]
         << "\n";
      std::printf("unhealthy %s %s\n", s.label.c_str(), s.unhealthy[k].c_str());
    }
  for (const auto& s : splits) {
    if (s.max_pitch.empty()) continue;
    const std::string line = formatText(
        "stand-up, %s: %d / %d runs stood (pitch >= %.1f rad) and walked >= %.1f m upright without a "
        "fall; max pitch median %.3f rad, upright distance median %.3f m\n",
        s.label.c_str(), s.stood_and_walked, s.runs, kStoodPitch, kWalkedDistance, quantile(s.max_pitch, 0.5),
        quantile(s.upright_distance, 0.5));
    md << "\n" << line;
    std::printf("%s", line.c_str());
  }
}

/// summary.md's solve-time ratio with what the times mean, and where along the horizon a
/// split's subsystems disagree (residual_by_node.csv).
void writeTimesAndResidual(std::ostream& md, const std::vector<SplitSummary>& splits, const SuiteArgs& a,
                           double mpc_rate) {
  const double ratio = quantile(splits[1].slowest_ms, 0.5) / quantile(splits[0].slowest_ms, 0.5);
  md << "\nMedian solve time, centralised / distributed (slowest subsystem): " << formatText("%.2f", ratio)
     << "\n"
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
    if (!s.base_consensus || s.node_residual.ticks == 0) continue;
    node_labels.push_back(s.label);
    node_profiles.push_back(&s.node_residual);
    const std::string line = formatText(
        "residual along the horizon, %s: its last fifth holds %.0f %% of the squared residual "
        "(residual_by_node.csv)\n",
        s.label.c_str(), 100.0 * s.node_residual.tailShare(0.2));
    md << "\n" << line;
    std::printf("%s", line.c_str());
  }
  if (!node_labels.empty())
    writeNodeResidualCsv((fs::path(a.out) / "residual_by_node.csv").string(), node_labels, node_profiles);
}

/// The summary files of a suite, fed its runs in the order one process runs them (run 0's
/// two MPCs, then run 1's, ...): runs.csv and ticks.csv as they come, the tables at the end.
class SuiteWriter {
 public:
  SuiteWriter(const SuiteArgs& a, const ScenarioConfig& sc) : a_(a), mpc_rate_(sc.mpc_rate), splits_(2) {
    fs::create_directories(a.out);
    splits_[0].label = "distributed";
    splits_[0].split = a.split.empty() ? sc.split : a.split;
    splits_[1].label = "centralised";
    splits_[1].split = a.baseline;
    runs_csv_.open(fs::path(a.out) / "runs.csv");
    ticks_csv_.open(fs::path(a.out) / "ticks.csv");
    if (!runs_csv_ || !ticks_csv_) throw std::runtime_error(a.out + ": cannot write runs.csv and ticks.csv");
    runs_csv_
        << "mpc,seed,fell,fell_at,mean_forward_velocity,velocity_rms_error,median_slowest_ms,median_wall_ms,"
           "median_residual,median_force_residual,failed_ticks,end_effector_rms_error,max_pitch,upright_"
           "distance,lifted_touchdowns,max_tilt,end_tilt,"
           "deadline_misses,healthy,on_time,worst_at_limit_share,worst_velocity_overrun,worst_reversals_per_"
           "second,longest_alternating_ticks,"
           "verdict\n";
    ticks_csv_ << "mpc,seed,tick,time,slowest_ms,wall_ms,residual,force_residual\n";
  }
  void add(const SuiteRun& run) {
    addRun(splits_[run.mpc], run.result, run.seed, mpc_rate_, runs_csv_, ticks_csv_);
  }
  void finish() {
    runs_csv_.close();
    ticks_csv_.close();
    std::ofstream md(fs::path(a_.out) / "summary.md");
    writeTables(md, splits_, a_);
    writeTimesAndResidual(md, splits_, a_, mpc_rate_);
    md.close();
    std::printf(
        "wrote %s/summary.md, runs.csv, ticks.csv, residual_by_node.csv, log_distributed.csv, "
        "log_centralised.csv\n",
        a_.out.c_str());
    if (a_.plots && runPlotScript("plot_closed_loop.py", a_.out))
      std::printf(
          "wrote %s/solve_time_histogram.png, residual_over_time.png, residual_along_horizon.png, "
          "phase_plots.png\n",
          a_.out.c_str());
  }

 private:
  const SuiteArgs& a_;
  double mpc_rate_;
  std::vector<SplitSummary> splits_;
  std::ofstream runs_csv_, ticks_csv_;
};

constexpr const char* kMpcLabels[2] = {"distributed", "centralised"};

/// The runs r with r % shards == shard, both MPCs each, handed to `sink` as they end.
template <typename Sink>
void runShard(const SuiteArgs& a, const ScenarioConfig& sc, int shard, int shards, Sink&& sink) {
  const std::string splits[2] = {a.split, a.baseline};
  const int mine = (a.runs - shard + shards - 1) / shards;
  ProgressPrinter progress(2 * mine);
  int done = 0;
  for (int r = shard; r < a.runs; r += shards) {
    const unsigned seed = a.seed + static_cast<unsigned>(r);
    for (int m = 0; m < 2; ++m) {
      ClosedLoopOptions o;
      o.split = splits[m];
      o.duration = a.duration;
      o.seed = seed;
      o.plugin_path = a.plugin_path;
      if (r == 0) o.log_csv = (fs::path(a.out) / ("log_" + std::string(kMpcLabels[m]) + ".csv")).string();
      SuiteRun run{r, m, seed, runClosedLoop(sc, o)};
      ++done;
      progress.update(done, "seed " + std::to_string(seed) + " " + kMpcLabels[m] + ": " +
                                (run.result.fell              ? "fell"
                                 : run.result.verdict.healthy ? "healthy"
                                                              : "unhealthy"));
      sink(run);
    }
  }
  progress.finish();
}

SuiteIdentity identityOf(const SuiteArgs& a, int shard, int shards) {
  SuiteIdentity id;
  id.scenario = a.scenario;
  id.split = a.split;
  id.baseline = a.baseline;
  id.runs = a.runs;
  id.seed = a.seed;
  id.duration = a.duration;
  id.shard = shard;
  id.shards = shards;
  return id;
}

/// The shards' runs in one process's order; throws naming what is missing, doubled or from
/// another suite.
std::vector<SuiteRun> mergedRuns(std::vector<SuiteShard> shards, const std::vector<std::string>& files) {
  if (shards.empty()) throw std::runtime_error("--merge: no shard files");
  const SuiteIdentity& id = shards.front().id;
  std::vector<std::string> shard_file(static_cast<std::size_t>(id.shards));
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const SuiteIdentity& other = shards[k].id;
    if (!other.sameSuiteAs(id))
      throw std::runtime_error("--merge: " + files[k] + " is from another suite (" + other.describe() +
                               ") than " + files[0] + " (" + id.describe() + ")");
    std::string& seen = shard_file[static_cast<std::size_t>(other.shard)];
    if (!seen.empty())
      throw std::runtime_error("--merge: shard " + std::to_string(other.shard) + " twice (" + seen + ", " +
                               files[k] + ")");
    seen = files[k];
  }
  for (int k = 0; k < id.shards; ++k)
    if (shard_file[static_cast<std::size_t>(k)].empty())
      throw std::runtime_error("--merge: shard " + std::to_string(k) + " of " + std::to_string(id.shards) +
                               " is missing (shard_" + std::to_string(k) + "_of_" +
                               std::to_string(id.shards) + ".runs)");
  std::vector<SuiteRun> runs(static_cast<std::size_t>(2 * id.runs));
  std::vector<bool> have(runs.size(), false);
  for (std::size_t k = 0; k < shards.size(); ++k)
    for (SuiteRun& run : shards[k].runs) {
      if (run.run < 0 || run.run >= id.runs || run.run % id.shards != shards[k].id.shard)
        throw std::runtime_error("--merge: " + files[k] + " has run " + std::to_string(run.run) +
                                 ", which is not its shard's");
      const std::size_t at = static_cast<std::size_t>(2 * run.run + run.mpc);
      if (have[at])
        throw std::runtime_error("--merge: " + files[k] + " has run " + std::to_string(run.run) + " twice");
      have[at] = true;
      runs[at] = std::move(run);
    }
  for (std::size_t at = 0; at < runs.size(); ++at)
    if (!have[at])
      throw std::runtime_error("--merge: run " + std::to_string(at / 2) + " (" + kMpcLabels[at % 2] +
                               ", seed " + std::to_string(id.seed + at / 2) +
                               ") is in no shard file: is a shard still running?");
  return runs;
}

/// The suite the shards' headers name, merged into a.out as one process would have written it.
int writeMerged(SuiteArgs a, const std::vector<SuiteShard>& shards, const std::vector<std::string>& files) {
  std::vector<SuiteRun> runs = mergedRuns(shards, files);
  const SuiteIdentity& id = shards.front().id;
  a.scenario = id.scenario;
  a.split = id.split;
  a.baseline = id.baseline;
  a.runs = id.runs;
  a.seed = id.seed;
  a.duration = id.duration;
  const ScenarioConfig sc = loadScenarioConfig(a.scenario);
  SuiteWriter writer(a, sc);
  for (const SuiteRun& run : runs) writer.add(run);
  // Run 0's logs are beside shard 0's records.
  for (std::size_t k = 0; k < shards.size(); ++k) {
    if (shards[k].id.shard != 0) continue;
    for (const char* label : kMpcLabels) {
      const fs::path log = fs::path(files[k]).parent_path() / ("log_" + std::string(label) + ".csv");
      const fs::path target = fs::path(a.out) / log.filename();
      if (fs::exists(log) && !fs::equivalent(log.parent_path(), fs::path(a.out)))
        fs::copy_file(log, target, fs::copy_options::overwrite_existing);
    }
  }
  writer.finish();
  return 0;
}

int mergeSuite(const SuiteArgs& a) {
  std::vector<SuiteShard> shards;
  for (const std::string& file : a.merge) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("--merge: " + file + ": cannot read");
    shards.push_back(readSuiteShard(in, file));
  }
  return writeMerged(a, shards, a.merge);
}

/// I/N into shard and shards; throws CLI::ValidationError saying what was expected.
void parseShard(const std::string& text, int runs, int& shard, int& shards) {
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &shard, &slash, &shards, &extra) != 3 || slash != '/' ||
      shards < 1 || shard < 0 || shard >= shards)
    throw CLI::ValidationError("--shard",
                               "expected I/N with 0 <= I < N (e.g. 0/4), or mpi; got '" + text + "'");
  if (shards > runs)
    throw CLI::ValidationError("--shard", std::to_string(shards) + " shards for " + std::to_string(runs) +
                                              " runs: some would have nothing to run");
}

int runSuite(const SuiteArgs& a) {
  if (!a.merge.empty()) return mergeSuite(a);
  if (a.scenario.empty() || a.baseline.empty())
    throw CLI::ValidationError("suite", "--scenario and --baseline are required (unless --merge)");
  const ScenarioConfig sc = loadScenarioConfig(a.scenario);
  if (a.shard.empty()) {
    SuiteWriter writer(a, sc);
    runShard(a, sc, 0, 1, [&](const SuiteRun& run) { writer.add(run); });
    writer.finish();
    return 0;
  }
  std::unique_ptr<MpiSession> mpi;
  int shard = 0, shards = 1;
  if (a.shard == "mpi") {
    mpi = std::make_unique<MpiSession>();
    shard = mpi->rank();
    shards = mpi->size();
    if (shards > a.runs)
      throw CLI::ValidationError("--shard", std::to_string(shards) + " MPI processes for " +
                                                std::to_string(a.runs) +
                                                " runs: some would have nothing to run");
  } else {
    parseShard(a.shard, a.runs, shard, shards);
  }
  // Each shard's records as they come (a shard cut short keeps what it ran).
  fs::create_directories(a.out);
  const std::string file =
      (fs::path(a.out) / ("shard_" + std::to_string(shard) + "_of_" + std::to_string(shards) + ".runs"))
          .string();
  std::ofstream records(file);
  if (!records) throw std::runtime_error(file + ": cannot write");
  std::ostringstream copy;  // what an MPI shard sends the root
  writeSuiteHeader(records, identityOf(a, shard, shards));
  writeSuiteHeader(copy, identityOf(a, shard, shards));
  runShard(a, sc, shard, shards, [&](const SuiteRun& run) {
    writeSuiteRun(records, run);
    records.flush();
    if (mpi) writeSuiteRun(copy, run);
  });
  records.close();
  std::printf("wrote %s\n", file.c_str());
  if (!mpi) {
    std::printf("merge the %d shards with: dwmpc suite --merge SHARD_FILES... --out DIR\n", shards);
    return 0;
  }
  const std::vector<std::string> texts = gatherToRoot(*mpi, copy.str());
  if (mpi->rank() != 0) return 0;
  std::vector<SuiteShard> parts;
  std::vector<std::string> names;
  for (std::size_t r = 0; r < texts.size(); ++r) {
    names.push_back("rank " + std::to_string(r) + "'s shard");
    std::istringstream in(texts[r]);
    parts.push_back(readSuiteShard(in, names.back()));
  }
  names.front() = file;  // run 0's logs are beside it
  return writeMerged(a, parts, names);
}

}  // namespace

void addSuiteCommand(CLI::App& app) {
  auto args = std::make_shared<SuiteArgs>();
  CLI::App* cmd = app.add_subcommand(
      "suite",
      "Seeded Monte Carlo of a closed-loop scenario: the scenario's (distributed) split against the "
      "centralised MPC, summary table and PNG figures");
  cmd->add_option("--scenario", args->scenario,
                  "Scenario file (configs/scenarios/*.toml); required unless --merge")
      ->check(CLI::ExistingFile);
  cmd->add_option("--split", args->split, "Split of the distributed MPC (default: the scenario's)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--baseline", args->baseline, "Split of the centralised MPC; required unless --merge")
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
  cmd->add_option(
      "--shard", args->shard,
      "Run part of the suite: I/N runs the runs r with r mod N = I into OUT/shard_I_of_N.runs (merge "
      "them with --merge); mpi: one shard per process of mpirun, merged by rank 0 into OUT");
  cmd->add_option(
         "--merge", args->merge,
         "Shard files (shard_I_of_N.runs) to merge into OUT's summary, runs.csv, ticks.csv and figures, "
         "as one process would have written them; the suite is the one their headers name")
      ->check(CLI::ExistingFile)
      ->excludes("--scenario")
      ->excludes("--shard");
  cmd->callback([args] { runSuite(*args); });
}

}  // namespace dwmpc::app
