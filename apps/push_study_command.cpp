#include "push_study_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dwmpc/config/problem_config.hpp>
#include <dwmpc/model/urdf_loader.hpp>
#include <dwmpc/mpi/mpi_transport.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <sstream>

#include "cli_checks.hpp"
#include "closed_loop.hpp"
#include "plot_script.hpp"
#include "progress_bar.hpp"
#include "summary_lines.hpp"

namespace dwmpc::app {

namespace {

namespace fs = std::filesystem;

struct PushStudyArgs {
  std::string scenario, split, baseline, out = "study_pushes";
  std::vector<std::string> plugin_path;
  int seeds = 10, directions = 8, steps = 6;
  unsigned seed = 1;
  double max_velocity_change = 1.0;  // [m/s] the bisection's upper end
  double settle = 1.0;               // [s] no push before
  double after = 1.5;                // [s] simulated after the push's start
  bool plots = true;
  std::string shard;  // mpi: the bisections spread over the processes of mpirun
};

/// One MPC's result in one direction: the largest velocity change every seed survived.
struct DirectionResult {
  std::string mpc;
  double direction = 0.0;       // [rad] in the world from x (the trot's heading), counter-clockwise
  double survived = 0.0;        // [m/s] every seed survived it
  double fell = NAN;            // [m/s] the smallest seen to fell some seed (NaN: none fell)
  bool survived_upper = false;  // even the bisection's upper end
};

/// pushes.csv (per MPC and direction), summary.md with the same lines on stdout, the plot.
void writePushResults(const PushStudyArgs& a, double mass, double push_duration,
                      const std::vector<std::pair<std::string, std::string>>& mpcs,
                      const std::vector<DirectionResult>& results) {
  std::ofstream csv(fs::path(a.out) / "pushes.csv");
  csv << "mpc,direction_deg,survived_velocity_change,survived_impulse,survived_force,fell_velocity_change,"
         "survived_upper_end\n";
  for (const auto& r : results)
    csv << r.mpc << ',' << r.direction * 180.0 / M_PI << ',' << r.survived << ',' << mass * r.survived << ','
        << mass * r.survived / push_duration << ',' << r.fell << ',' << r.survived_upper << '\n';
  csv.close();

  SummaryLines lines;
  lines.add(
      "robot          %.2f kg; pushes of %.2f s at the trunk's centre of mass, one per run, %.1f-%.1f s "
      "into the run (seeded), %.1f s simulated after",
      mass, push_duration, a.settle, a.settle + 0.5, a.after);
  lines.add(
      "survived       the largest velocity change every one of %d seeds survived, per direction "
      "(bisection, %d steps from %.2f m/s; resolution %.3f m/s)",
      a.seeds, a.steps, a.max_velocity_change, a.max_velocity_change / std::pow(2.0, a.steps));
  for (const auto& [label, split] : mpcs) {
    double worst = INFINITY;
    for (const auto& r : results)
      if (r.mpc == label) {
        worst = std::min(worst, r.survived);
        lines.add("  %-12s %4.0f deg: %.3f m/s = %.2f N s (%.0f N x %.2f s)%s", label.c_str(),
                  r.direction * 180.0 / M_PI, r.survived, mass * r.survived,
                  mass * r.survived / push_duration, push_duration,
                  r.survived_upper ? ", the upper end: more may be survived" : "");
      }
    lines.add("%-14s every direction: %.3f m/s = %.2f N s (%.0f N x %.2f s) (%s)", label.c_str(), worst,
              mass * worst, mass * worst / push_duration, push_duration, fs::path(split).filename().c_str());
  }
  std::ofstream md(fs::path(a.out) / "summary.md");
  md << "# study pushes " << fs::path(a.scenario).filename().string() << "\n\n";
  lines.writeMarkdown(md);
  md.close();
  lines.print();
  std::printf("wrote %s/pushes.csv, runs.csv, summary.md\n", a.out.c_str());
  if (a.plots && runPlotScript("plot_pushes.py", a.out))
    std::printf("wrote %s/pushes_polar.png\n", a.out.c_str());
}

/// The largest velocity change `survives` holds, by bisection from `upper` in `steps`
/// steps, into r (survived, fell, survived_upper); false when the upper end itself is
/// survived (nothing bisected).
bool bisect(const std::function<bool(double)>& survives, double upper, int steps, DirectionResult& r) {
  double lo = 0.0, hi = upper;
  if (survives(hi)) {
    r.survived = hi;
    r.survived_upper = true;
    return false;
  }
  r.fell = hi;
  for (int step = 0; step < steps; ++step) {
    const double mid = 0.5 * (lo + hi);
    if (survives(mid))
      lo = mid;
    else
      hi = r.fell = mid;
  }
  r.survived = lo;
  return true;
}

/// One bisection's outcome and the runs.csv lines it wrote: what a process hands rank 0.
struct UnitOutcome {
  DirectionResult result;
  std::string runs_csv;
};

/// The units as text for gatherToRoot: per unit its index, the result's numbers in
/// hexadecimal floating point (exact) and its runs.csv lines.
std::string packUnits(const std::vector<std::pair<int, UnitOutcome>>& units) {
  std::string out;
  char head[200];
  for (const auto& [index, u] : units) {
    const std::size_t lines =
        static_cast<std::size_t>(std::count(u.runs_csv.begin(), u.runs_csv.end(), '\n'));
    std::snprintf(head, sizeof head, "%d %a %a %d %zu\n", index, u.result.survived, u.result.fell,
                  u.result.survived_upper ? 1 : 0, lines);
    out += head + u.runs_csv;
  }
  return out;
}

void unpackUnits(const std::string& text, std::vector<UnitOutcome>& units) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    int index = -1, upper = 0;
    double survived = NAN, fell = NAN;
    std::size_t lines = 0;
    char survived_text[64], fell_text[64];
    if (std::sscanf(line.c_str(), "%d %63s %63s %d %zu", &index, survived_text, fell_text, &upper, &lines) !=
            5 ||
        index < 0 || index >= static_cast<int>(units.size()))
      throw std::runtime_error("study pushes: a malformed result from another process: '" + line + "'");
    survived = std::strtod(survived_text, nullptr);
    fell = std::strtod(fell_text, nullptr);
    UnitOutcome& u = units[static_cast<std::size_t>(index)];
    u.result.survived = survived;
    u.result.fell = fell;
    u.result.survived_upper = upper != 0;
    for (std::size_t k = 0; k < lines && std::getline(in, line); ++k) u.runs_csv += line + "\n";
  }
}

int runPushStudy(const PushStudyArgs& a) {
  const ScenarioConfig sc = loadScenarioConfig(a.scenario);
  const double mass = buildProblem(loadProblemConfig(sc.problem)).model->totalMass();
  const double push_duration = sc.pushes.duration > 0 ? sc.pushes.duration : 0.1;
  // With --shard mpi each process bisects every size-th direction; rank 0 writes the results.
  std::unique_ptr<MpiSession> mpi;
  if (a.shard == "mpi") mpi = std::make_unique<MpiSession>();
  const int rank = mpi ? mpi->rank() : 0, processes = mpi ? mpi->size() : 1;
  if (rank == 0) fs::create_directories(a.out);
  std::vector<std::pair<std::string, std::string>> mpcs = {
      {"distributed", a.split.empty() ? sc.split : a.split}};
  if (!a.baseline.empty()) mpcs.emplace_back("centralised", a.baseline);
  // Each seed pushes at its own moment of the gait, the same for every magnitude and MPC.
  std::vector<double> push_time(static_cast<std::size_t>(a.seeds));
  for (int s = 0; s < a.seeds; ++s) {
    std::mt19937 rng(a.seed + static_cast<unsigned>(s));
    push_time[static_cast<std::size_t>(s)] = a.settle + std::uniform_real_distribution<double>(0.0, 0.5)(rng);
  }
  // A unit: one MPC's bisection in one direction, in the order one process runs them.
  const int units = static_cast<int>(mpcs.size()) * a.directions;
  if (processes > units)
    throw CLI::ValidationError("--shard", std::to_string(processes) + " MPI processes for " +
                                              std::to_string(units) +
                                              " bisections: some would have nothing to do");
  const int mine = (units - rank + processes - 1) / processes;
  // At most steps + 1 magnitudes per direction, each run over the seeds until one falls.
  ProgressPrinter progress(mine * (a.steps + 1) * a.seeds);
  int done = 0;
  std::vector<UnitOutcome> outcomes(static_cast<std::size_t>(units));
  std::vector<std::pair<int, UnitOutcome>> my_units;
  for (int unit = rank; unit < units; unit += processes) {
    const auto& [label, split] = mpcs[static_cast<std::size_t>(unit / a.directions)];
    const int d = unit % a.directions;
    UnitOutcome& out = outcomes[static_cast<std::size_t>(unit)];
    DirectionResult& r = out.result;
    r.mpc = label;
    r.direction = 2.0 * M_PI * d / a.directions;
    int first_seed = 0;  // the seed that fell last is tried first
    std::ostringstream runs_csv;
    // Whether every seed survives a push of this velocity change.
    auto survives = [&](double dv) {
      for (int k = 0; k < a.seeds; ++k) {
        const int s = (first_seed + k) % a.seeds;
        ClosedLoopOptions o;
        o.split = split;
        o.plugin_path = a.plugin_path;
        o.seed = a.seed + static_cast<unsigned>(s);
        const double t0 = push_time[static_cast<std::size_t>(s)], f = mass * dv / push_duration;
        o.only_push =
            ScheduledPush{t0, t0 + push_duration, f * Vec3(std::cos(r.direction), std::sin(r.direction), 0)};
        o.duration = t0 + a.after;
        const ClosedLoopResult res = runClosedLoop(sc, o);
        runs_csv << label << ',' << r.direction * 180.0 / M_PI << ',' << o.seed << ',' << t0 << ',' << dv
                 << ',' << mass * dv << ',' << f << ',' << res.fell << ',' << res.fell_at << ','
                 << res.verdict.healthy << '\n';
        char text[160];
        std::snprintf(text, sizeof(text), "%s %.0f deg, %.3f m/s, seed %u: %s", label.c_str(),
                      r.direction * 180.0 / M_PI, dv, o.seed, res.fell ? "fell" : "stood");
        progress.update(++done, text);
        if (res.fell) {
          first_seed = s;
          done += a.seeds - 1 - k;  // the seeds not run at this magnitude
          return false;
        }
      }
      return true;
    };
    if (!bisect(survives, a.max_velocity_change, a.steps, r))
      done += a.steps * a.seeds;  // the upper end stood
    out.runs_csv = runs_csv.str();
    my_units.emplace_back(unit, out);
  }
  progress.finish();
  if (mpi) {
    const std::vector<std::string> texts = gatherToRoot(*mpi, packUnits(my_units));
    if (rank != 0) return 0;
    for (std::size_t p = 1; p < texts.size(); ++p) unpackUnits(texts[p], outcomes);
    for (int unit = 0; unit < units; ++unit) {  // the labels and directions are everybody's
      DirectionResult& r = outcomes[static_cast<std::size_t>(unit)].result;
      r.mpc = mpcs[static_cast<std::size_t>(unit / a.directions)].first;
      r.direction = 2.0 * M_PI * (unit % a.directions) / a.directions;
    }
  }
  std::ofstream runs_csv(fs::path(a.out) / "runs.csv");
  runs_csv << "mpc,direction_deg,seed,push_time,velocity_change,impulse,force,fell,fell_at,healthy\n";
  std::vector<DirectionResult> results;
  for (const UnitOutcome& u : outcomes) {
    runs_csv << u.runs_csv;
    results.push_back(u.result);
  }
  runs_csv.close();
  writePushResults(a, mass, push_duration, mpcs, results);
  return 0;
}

}  // namespace

void addPushStudy(CLI::App* study) {
  auto args = std::make_shared<PushStudyArgs>();
  CLI::App* cmd = study->add_subcommand(
      "pushes",
      "Push recovery: per direction, the largest push (a velocity change of the robot, so an impulse per kg) "
      "that the scenario's MPC and the centralised one survive in every seed; bisection, CSV and a polar "
      "plot");
  cmd->add_option("--scenario", args->scenario, "Scenario file (configs/scenarios/*.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--split", args->split, "Split of the distributed MPC (default: the scenario's)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--baseline", args->baseline,
                  "Split of the centralised MPC (default: none, the scenario's alone)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--seeds", args->seeds, "Seeds (push moments) per magnitude")
      ->check(integerIn(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "First seed")->capture_default_str();
  cmd->add_option("--directions", args->directions,
                  "Directions, evenly spaced from the world x axis (the trot's heading)")
      ->check(integerIn(1, 360))
      ->capture_default_str();
  cmd->add_option("--steps", args->steps, "Bisection steps per direction")
      ->check(integerIn(0, 30))
      ->capture_default_str();
  cmd->add_option("--max-velocity-change", args->max_velocity_change,
                  "Upper end of the bisection [m/s]: the push's impulse per kg of robot")
      ->check(finiteIn(1e-3, 100.0, "m/s"))
      ->capture_default_str();
  cmd->add_option("--settle", args->settle, "Seconds before the push window (half a second long)")
      ->check(finiteIn(0.0, 100.0, "seconds"))
      ->capture_default_str();
  cmd->add_option("--after", args->after, "Seconds simulated after the push starts")
      ->check(finiteIn(0.1, 100.0, "seconds"))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output directory")->capture_default_str();
  cmd->add_option("--plugin-path", args->plugin_path, "Extra directories to search for backend plugins");
  cmd->add_flag("!--no-plots", args->plots, "Skip the PNG");
  cmd->add_option("--shard", args->shard,
                  "mpi: spread the bisections (MPC x direction) over the processes of mpirun; rank 0 writes "
                  "the results, the same as one process would")
      ->check(CLI::IsMember({"mpi"}));
  cmd->callback([args] { runPushStudy(*args); });
}

}  // namespace dwmpc::app
