#include "sim_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <dwmpc/mpi/mpi_transport.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "closed_loop.hpp"
#include "solver_setup.hpp"
#include "summary_lines.hpp"

namespace dwmpc::app {

namespace {

struct SimArgs {
  std::string scenario, split, out = "sim_out";
  double duration = -1;
  unsigned seed = 1;
  bool json = false, video = false;
  std::vector<std::string> plugin_path;
  std::vector<double> snapshots;
  std::string image_size = "960x540";
  std::string fault;
  std::string transport = "threads";
};

/// A JSON string literal.
std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

/// A JSON array of string literals.
std::string jsonStrings(const std::vector<std::string>& texts) {
  std::string out = "[";
  for (std::size_t i = 0; i < texts.size(); ++i) out += (i ? ", " : "") + jsonString(texts[i]);
  return out + "]";
}

/// A JSON number, or null for NaN (JSON has no NaN).
std::string jsonNumber(double x, const char* format = "%.5f") {
  if (!std::isfinite(x)) return "null";
  return formatText(format, x);
}

/// The joints' health as a JSON array.
std::string jointsJson(const ClosedLoopResult& r) {
  std::string out = "[";
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointHealth& h = r.joints[j];
    out += formatText(
        "%s{\"name\": \"%s\", \"kp\": %s, \"kd\": %s, \"torque_limit\": %s, "
        "\"at_limit_share\": %.5f, \"max_commanded\": %s, \"velocity_limit\": %s, "
        "\"max_velocity_overrun\": %s, \"reversals_per_second\": %.2f, \"alternating_ticks\": %d}",
        j ? ", " : "", h.name.c_str(), jsonNumber(r.kp[static_cast<Eigen::Index>(j)], "%.6g").c_str(),
        jsonNumber(r.kd[static_cast<Eigen::Index>(j)], "%.6g").c_str(),
        jsonNumber(h.torque_limit, "%.3f").c_str(), h.at_limit_share,
        jsonNumber(h.max_commanded, "%.6g").c_str(), jsonNumber(h.velocity_limit, "%.3f").c_str(),
        jsonNumber(std::max(0.0, h.max_velocity_overrun), "%.6g").c_str(), h.reversals_per_second,
        h.alternating_ticks);
  }
  return out + "]";
}

/// Per joint: gains, limits and health (joints.csv).
void writeJointsCsv(const std::string& path, const ClosedLoopResult& r) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot write");
  f << "joint,reflected_inertia,kp,kd,torque_limit,at_limit_share,max_commanded,velocity_limit,max_velocity_"
       "overrun,"
       "reversals_per_second,alternating_ticks\n";
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointHealth& h = r.joints[j];
    f << h.name << ',' << r.reflected_inertia[static_cast<Eigen::Index>(j)] << ','
      << r.kp[static_cast<Eigen::Index>(j)] << ',' << r.kd[static_cast<Eigen::Index>(j)] << ','
      << h.torque_limit << ',' << h.at_limit_share << ',' << h.max_commanded << ',' << h.velocity_limit << ','
      << std::max(0.0, h.max_velocity_overrun) << ',' << h.reversals_per_second << ',' << h.alternating_ticks
      << '\n';
  }
}

/// The joint that comes worst by one measure, as "name value".
template <typename Measure>
std::string worstJoint(const ClosedLoopResult& r, Measure measure, const char* format) {
  std::size_t worst = 0;
  for (std::size_t j = 1; j < r.joints.size(); ++j)
    if (measure(r.joints[j]) > measure(r.joints[worst])) worst = j;
  if (r.joints.empty()) return "-";
  return r.joints[worst].name + " " + formatText(format, measure(r.joints[worst]));
}

/// The closed loop's options from the command line (--image-size and --fault checked).
ClosedLoopOptions simOptions(const SimArgs& a) {
  ClosedLoopOptions o;
  o.split = a.split;
  o.duration = a.duration;
  o.seed = a.seed;
  o.plugin_path = a.plugin_path;
  o.log_csv = (std::filesystem::path(a.out) / "log.csv").string();
  o.snapshot_times = a.snapshots;
  o.picture_dir = a.out;
  if (a.video) o.video_path = (std::filesystem::path(a.out) / "sim.mp4").string();
  if (std::sscanf(a.image_size.c_str(), "%dx%d", &o.image_width, &o.image_height) != 2 ||
      o.image_width <= 0 || o.image_height <= 0 || o.image_width > 8192 || o.image_height > 8192)
    throw CLI::ValidationError("--image-size",
                               "expected WIDTHxHEIGHT in pixels, e.g. 960x540, got '" + a.image_size + "'");
  if (!a.fault.empty()) {
    try {
      o.fault = parseFaultSpec(a.fault);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--fault", e.what());
    }
  }
  return o;
}

/// The run as one JSON object on stdout (--json).
void printJson(const SimArgs& a, const ClosedLoopOptions& o, const ClosedLoopResult& r, double res_med,
               double tail_share) {
  std::printf(
      "{\"scenario\": \"%s\", \"split\": \"%s\", \"seed\": %u, \"fell\": %s, \"simulated_s\": %.3f, "
      "\"mean_forward_velocity\": %s, \"commanded_velocity\": %.4f, \"velocity_rms_error\": %s, "
      "\"solve_ms\": {\"min\": %s, \"median\": %s, \"p95\": %s, \"max\": %s}, "
      "\"wall_ms_median\": %s, \"wall_ms_max\": %s, \"deadline_ms\": %.3f, \"deadline_misses\": %d, "
      "\"residual_median\": %s, \"ticks\": %d, \"failed_ticks\": %d, "
      "\"pushes\": %d, \"log\": \"%s\", \"snapshots\": %zu, \"end_effector_rms_error_m\": %s, "
      "\"max_pitch_rad\": %s, \"upright_distance_m\": %s, \"lifted_touchdowns\": %d, \"max_tilt_rad\": %.4f, "
      "\"end_tilt_rad\": %.4f, "
      "\"residual_last_fifth_share\": %s, \"fault\": %s, \"failures\": %s, "
      "\"failed_at_end\": %s, \"healthy\": %s, \"verdict\": %s, \"on_time\": %s, \"lateness\": %s, "
      "\"fall_reason\": %s, "
      "\"push_max_force\": %.3f, \"push_duration\": %.3f, \"robot_mass\": %.3f, \"joints\": %s, "
      "\"transport\": %s, \"exchange_ms_median\": %s, \"force_residual_median\": %s, \"base_owners\": %s}\n",
      a.scenario.c_str(), r.split.c_str(), a.seed, r.fell ? "true" : "false", r.simulated_seconds,
      jsonNumber(r.mean_forward_velocity).c_str(), r.commanded_velocity,
      jsonNumber(r.velocity_rms_error).c_str(), jsonNumber(quantile(r.slowest_ms, 0), "%.3f").c_str(),
      jsonNumber(quantile(r.slowest_ms, 0.5), "%.3f").c_str(),
      jsonNumber(quantile(r.slowest_ms, 0.95), "%.3f").c_str(),
      jsonNumber(quantile(r.slowest_ms, 1), "%.3f").c_str(),
      jsonNumber(quantile(r.wall_ms, 0.5), "%.3f").c_str(),
      jsonNumber(quantile(r.wall_ms, 1), "%.3f").c_str(), r.deadline_ms, r.deadline_misses,
      jsonNumber(res_med, "%.3e").c_str(), r.ticks, r.failed_ticks, r.pushes, o.log_csv.c_str(),
      r.snapshots.size(), jsonNumber(r.end_effector_rms_error).c_str(), jsonNumber(r.max_pitch).c_str(),
      jsonNumber(r.upright_distance).c_str(), r.lifted_touchdowns, r.max_tilt, r.end_tilt,
      jsonNumber(tail_share, "%.4f").c_str(), o.fault ? jsonString(o.fault->describe()).c_str() : "null",
      jsonString(r.failures).c_str(), r.failed_at_end ? "true" : "false",
      r.verdict.healthy ? "true" : "false", jsonString(r.verdict.text()).c_str(),
      r.verdict.on_time ? "true" : "false", jsonString(r.verdict.lateness).c_str(),
      jsonString(r.fall_reason).c_str(), r.push_max_force, r.push_duration, r.robot_mass,
      jointsJson(r).c_str(), jsonString(r.transport.empty() ? "threads" : r.transport).c_str(),
      jsonNumber(quantile(r.exchange_ms, 0.5), "%.4f").c_str(),
      jsonNumber(quantile(r.force_residual, 0.5), "%.3e").c_str(), jsonStrings(r.base_owners).c_str());
}

/// The summary lines: printed unless --json, and kept in summary.md for `dwmpc report`.
SummaryLines simSummary(const SimArgs& a, const ClosedLoopOptions& o, const ClosedLoopResult& r,
                        double res_med, double tail_share, const std::string& node_csv) {
  SummaryLines lines;
  lines.add("split          %s (%zu subsystems)", r.split.c_str(), r.subsystems.size());
  lines.add(
      "result         %s after %.2f s simulated, %d push%s (up to %.1f N x %.2f s: %.3f m/s on %.1f kg)",
      r.fell ? ((r.stopped ? "STOPPED (" : "FELL (") + r.fall_reason + ")").c_str() : "did not fall",
      r.simulated_seconds, r.pushes, r.pushes == 1 ? "" : "es", r.push_max_force, r.push_duration,
      r.push_max_force * r.push_duration / r.robot_mass, r.robot_mass);
  lines.add("health         %s", r.verdict.text().c_str());
  lines.add("real time      %s", r.verdict.on_time ? "on time (at most 1 % of ticks past the deadline)"
                                                   : ("LATE: " + r.verdict.lateness).c_str());
  const std::string joints_csv = (std::filesystem::path(a.out) / "joints.csv").string();
  writeJointsCsv(joints_csv, r);
  lines.add(
      "joints         most at the torque limit %s; largest velocity overrun %s; most torque reversals %s; "
      "longest tick-to-tick flip %s (%s)",
      worstJoint(
          r, [](const JointHealth& h) { return 100.0 * h.at_limit_share; }, "%.1f %%")
          .c_str(),
      worstJoint(
          r, [](const JointHealth& h) { return std::max(0.0, h.max_velocity_overrun); }, "%.2f rad/s")
          .c_str(),
      worstJoint(
          r, [](const JointHealth& h) { return h.reversals_per_second; }, "%.0f /s")
          .c_str(),
      worstJoint(
          r, [](const JointHealth& h) { return static_cast<double>(h.alternating_ticks); }, "%.0f ticks")
          .c_str(),
      joints_csv.c_str());
  if (o.fault) lines.add("fault          injected: %s", o.fault->describe().c_str());
  if (!r.failures.empty())
    lines.add("failures       %d ticks with a failed subsystem (plan kept): %s", r.failed_ticks,
              r.failures.c_str());
  lines.add(
      "attitude       the base's up axis at most %.3f rad from the planned one (at %.2f s), %.3f rad in the "
      "last second",
      r.max_tilt, r.max_tilt_at, r.end_tilt);
  lines.add("velocity       mean forward %s m/s (command %.3f), rms error %s m/s (after 1 s)",
            figure(r.mean_forward_velocity).c_str(), r.commanded_velocity,
            figure(r.velocity_rms_error).c_str());
  if (!std::isnan(r.end_effector_rms_error))
    lines.add("end effector   rms error %.4f m along its path (after 1 s)", r.end_effector_rms_error);
  if (!std::isnan(r.max_pitch))
    lines.add("stand-up       max pitch %.3f rad, %.3f m walked upright, lifted feet down in %d steps",
              r.max_pitch, r.upright_distance, r.lifted_touchdowns);
  lines.add(
      "solve time     slowest subsystem (CPU) min %s / median %s / p95 %s / max %s ms; wall median %s ms",
      figure(quantile(r.slowest_ms, 0), "%.2f").c_str(), figure(quantile(r.slowest_ms, 0.5), "%.2f").c_str(),
      figure(quantile(r.slowest_ms, 0.95), "%.2f").c_str(), figure(quantile(r.slowest_ms, 1), "%.2f").c_str(),
      figure(quantile(r.wall_ms, 0.5), "%.2f").c_str());
  if (!r.transport.empty())
    lines.add(
        "transport      %s; exchanges median %s ms per tick (waits for the slowest process and the "
        "measurement included)",
        r.transport.c_str(), figure(quantile(r.exchange_ms, 0.5), "%.3f").c_str());

  lines.add("deadline       %.2f ms (the MPC period): %d of %d ticks over it (wall time; the longest %s ms)",
            r.deadline_ms, r.deadline_misses, r.ticks, figure(quantile(r.wall_ms, 1), "%.2f").c_str());
  if (r.subsystems.size() > 1 && !r.hasBaseConsensus())
    lines.add(
        "residual       none: %s alone has the floating base, the others take its motion (%d of %d MPC "
        "ticks with a failed subsystem)",
        r.base_owners.front().c_str(), r.failed_ticks, r.ticks);
  else
    lines.add("residual       median %s over %d MPC ticks (%d with a failed subsystem)",
              figure(res_med, "%.2e").c_str(), r.ticks, r.failed_ticks);
  if (std::isfinite(tail_share))
    lines.add(
        "               along the horizon: the plan's last fifth holds %.0f %% of the squared residual (%s)",
        100.0 * tail_share, node_csv.c_str());
  if (std::any_of(r.force_residual.begin(), r.force_residual.end(), [](double f) { return f > 0.0; }))
    lines.add("               shared contact forces (the copies against their mean): median %s N",
              figure(quantile(r.force_residual, 0.5), "%.2e").c_str());
  lines.add("log            %s", o.log_csv.c_str());
  for (const auto& s : r.snapshots) lines.add("snapshot       %s", s.c_str());
  if (!o.video_path.empty()) lines.add("video          %s", o.video_path.c_str());
  return lines;
}

int runSim(const SimArgs& a) {
  const ScenarioConfig sc = loadScenarioConfig(a.scenario);
  ClosedLoopOptions o = simOptions(a);
  if (const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
      size && a.transport != "mpi" && std::atoi(size) > 1)
    throw CLI::ValidationError("--transport", "started by mpirun as " + std::string(size) +
                                                  " processes: add --transport mpi (else each would run the "
                                                  "whole simulation into the same --out)");
  // MPI before any thread starts; it lives until the run's transport is gone.
  std::unique_ptr<MpiSession> mpi;
  if (a.transport == "mpi") {
    mpi = std::make_unique<MpiSession>();
    const MpiSession* session = mpi.get();
    o.transport = [session](const std::vector<std::string>& names) {
      return std::make_shared<MpiTransport>(*session, names);
    };
  }
  const bool root = !mpi || mpi->rank() == 0;
  if (root) std::filesystem::create_directories(a.out);
  if (!a.json && root) std::printf("sim %s (seed %u) ...\n", a.scenario.c_str(), a.seed);
  const ClosedLoopResult r = runClosedLoop(sc, o);
  if (r.follower) return 0;  // the root reports
  const std::string node_csv = (std::filesystem::path(a.out) / "residual_by_node.csv").string();
  const bool consensus = r.hasBaseConsensus();  // one base owner has nothing to agree on
  if (consensus && r.node_residual.ticks > 0)
    writeNodeResidualCsv(node_csv, {std::filesystem::path(r.split).stem().string()}, {&r.node_residual});
  const double res_med = quantile(r.residual, 0.5);
  // Share of the squared residual on the plan's last fifth (NaN for one subsystem).
  const double tail_share = consensus ? r.node_residual.tailShare(0.2) : std::nan("");
  if (a.json) printJson(a, o, r, res_med, tail_share);
  // The summary: printed unless --json, and kept in summary.md for `dwmpc report`.
  const SummaryLines lines = simSummary(a, o, r, res_med, tail_share, node_csv);
  std::ofstream md(std::filesystem::path(a.out) / "summary.md");
  md << "# sim " << std::filesystem::path(a.scenario).filename().string() << " (seed " << a.seed << ")\n\n";
  lines.writeMarkdown(md);
  if (!a.json) lines.print();
  return r.fell ? 1 : 0;
}

}  // namespace

void addSimCommand(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sim", "Closed-loop MPC in MuJoCo: one run of a scenario; exits 1 when the robot falls");
  cmd->add_option("--scenario", args->scenario, "Scenario file (configs/scenarios/*.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--split", args->split, "Split definition (default: the scenario's)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--duration", args->duration, "Simulated seconds (default: the scenario's)")
      ->check(finiteIn(kMinScenarioDuration, kMaxScenarioDuration, "seconds"));
  cmd->add_option("--seed", args->seed, "Seed of the pushes")->capture_default_str();
  cmd->add_option("--out", args->out, "Output directory (log.csv; residual_by_node.csv for a split)")
      ->capture_default_str();
  cmd->add_option("--plugin-path", args->plugin_path, "Extra directories to search for backend plugins");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_option("--snapshots", args->snapshots,
                  "Times [s] of PNG snapshots of the scene (rendered headless), e.g. 0.5,2.5")
      ->delimiter(',')
      ->check(finiteIn(0.0, kMaxScenarioDuration, "seconds"));
  cmd->add_option("--fault", args->fault,
                  "Inject a fault: SUBSYSTEM:KIND@TICK[-LAST], KIND nan (a non-finite iterate), throw, "
                  "late (1.5 MPC periods late) or kill (SIGKILL to the process solving it); e.g. "
                  "front:throw@30-34; plant:nan@TICK makes the simulated state non-finite");
  cmd->add_option("--transport", args->transport,
                  "Where the subsystems are solved: threads (this process) or mpi (one process per "
                  "subsystem or fewer, started by mpirun; rank 0 runs the simulation)")
      ->check(CLI::IsMember({"threads", "mpi"}))
      ->capture_default_str();
  cmd->add_flag("--video", args->video, "Also write OUT/sim.mp4 (30 fps, through ffmpeg)");
  cmd->add_option("--image-size", args->image_size, "Snapshot and video size WIDTHxHEIGHT")
      ->capture_default_str();
  cmd->callback([args] {
    const int code = runSim(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace dwmpc::app
