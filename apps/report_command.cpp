#include "report_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#ifndef DWMPC_VERSION
#define DWMPC_VERSION "unknown"
#endif

namespace dwmpc::app {

namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string out = "report", title = "dwmpc report";
};

/// What a command leaves in its output directory: the summary to quote and the figures,
/// in the order a reader wants them (others follow, sorted).
struct OutputKind {
  const char* title;
  const char* summary;  // Markdown file
  const char* marker;   // a second file that tells the commands apart
  std::vector<const char*> figures;
};

const std::vector<OutputKind>& outputKinds() {
  static const std::vector<OutputKind> kinds = {
      {"Solver comparison (dwmpc compare)",
       "results.md",
       "results.csv",
       {"time_per_backend.png", "cost_vs_iteration.png", "violation_vs_iteration.png"}},
      {"Consensus convergence (dwmpc study convergence)",
       "summary.md",
       "residuals.csv",
       {"residual_convergence.png"}},
      {"Closed loop (dwmpc suite)",
       "summary.md",
       "ticks.csv",
       {"solve_time_histogram.png", "residual_over_time.png", "residual_along_horizon.png",
        "phase_plots.png"}},
      {"Closed-loop run (dwmpc sim)", "summary.md", "log.csv", {}},  // its snapshots, sorted by time
  };
  return kinds;
}

const OutputKind& kindOf(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": no such directory");
  for (const OutputKind& k : outputKinds())
    if (fs::is_regular_file(dir / k.summary) && fs::is_regular_file(dir / k.marker)) return k;
  throw std::runtime_error(
      dir.string() +
      ": not the output of dwmpc compare, study convergence, suite or sim (expected "
      "results.md with results.csv, or summary.md with residuals.csv, ticks.csv or log.csv)");
}

/// The Markdown file with its headings two levels down, under the report's section heading.
std::string demotedMarkdown(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) out << (line.rfind('#', 0) == 0 ? "##" : "") << line << "\n";
  return out.str();
}

std::vector<fs::path> figuresOf(const fs::path& dir, const OutputKind& kind) {
  std::vector<fs::path> known, others;
  for (const char* name : kind.figures)
    if (fs::is_regular_file(dir / name)) known.push_back(dir / name);
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path p = entry.path();
    if (p.extension() == ".png" && std::find(known.begin(), known.end(), p) == known.end())
      others.push_back(p);
  }
  std::sort(others.begin(), others.end());
  known.insert(known.end(), others.begin(), others.end());
  return known;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown CPU";
}

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char s[32];
  std::strftime(s, sizeof s, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return s;
}

int runReport(const ReportArgs& a) {
  struct Section {
    fs::path dir;
    const OutputKind* kind;
  };
  std::vector<Section> sections;  // every directory checked before anything is written
  for (const std::string& d : a.dirs) sections.push_back({fs::path(d), &kindOf(d)});

  const fs::path out(a.out), figures = out / "figures";
  fs::create_directories(figures);
  std::ofstream md(out / "report.md");
  if (!md) throw std::runtime_error((out / "report.md").string() + ": cannot write");
  md << "# " << a.title << "\n\n"
     << "Generated " << utcNow() << " by dwmpc " << DWMPC_VERSION << " on " << cpuModel() << " ("
     << std::thread::hardware_concurrency()
     << " CPUs). The figures are those of the runs below, on the machine they ran on; timings "
        "from another machine compare by their ratios, not their values.\n\n";
  for (std::size_t i = 0; i < sections.size(); ++i)
    md << i + 1 << ". " << sections[i].kind->title << ": `" << sections[i].dir.string() << "`\n";
  int figure_count = 0;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const Section& s = sections[i];
    md << "\n## " << i + 1 << ". " << s.kind->title << ": `" << s.dir.string() << "`\n\n"
       << demotedMarkdown(s.dir / s.kind->summary);
    for (const fs::path& png : figuresOf(s.dir, *s.kind)) {
      // Copied next to the report, so that the report directory travels on its own.
      const std::string name = std::to_string(i + 1) + "-" + png.filename().string();
      fs::copy_file(png, figures / name, fs::copy_options::overwrite_existing);
      md << "\n![" << png.stem().string() << "](figures/" << name << ")\n";
      ++figure_count;
    }
  }
  md.close();
  std::printf("wrote %s: %zu sections, %d figures (in %s)\n", (out / "report.md").c_str(), sections.size(),
              figure_count, figures.c_str());
  return 0;
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "One Markdown report from output directories of compare, study convergence, suite and sim: "
      "their summaries and figures, and the machine they ran on");
  cmd->add_option("dirs", args->dirs, "Output directories, in the order of the report's sections")
      ->required();
  cmd->add_option("--out", args->out, "Report directory (report.md and its figures)")->capture_default_str();
  cmd->add_option("--title", args->title, "The report's title")->capture_default_str();
  cmd->callback([args] {
    const int code = runReport(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace dwmpc::app
