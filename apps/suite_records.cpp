#include "suite_records.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace dwmpc::app {

namespace {

constexpr const char* kMagic = "dwmpc-suite-shard 1";

std::string hex(double x) {
  char s[40];
  std::snprintf(s, sizeof s, "%a", x);
  return s;
}

/// A text on one line.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

void numbers(std::ostream& out, const char* key, const std::vector<double>& values) {
  out << key << ' ' << values.size();
  for (double x : values) out << ' ' << hex(x);
  out << '\n';
}

/// key value lines, read back by key.
class Fields {
 public:
  Fields(std::string file, int line) : file_(std::move(file)), line_(line) {}
  void set(const std::string& key, std::string value) { values_[key] = std::move(value); }
  void setLine(int line) { line_ = line; }
  bool empty() const { return values_.empty(); }
  const std::string& text(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) fail("no '" + key + "'");
    return it->second;
  }
  double number(const std::string& key) const { return parse(text(key), key); }
  int integer(const std::string& key) const {
    const double x = number(key);
    if (x != std::floor(x) || std::abs(x) > 1e9) fail("'" + key + "' is not an integer");
    return static_cast<int>(x);
  }
  std::vector<double> list(const std::string& key) const {
    std::istringstream in(text(key));
    std::size_t count = 0;
    if (!(in >> count) || count > 100000000) fail("'" + key + "' does not start with its count");
    std::vector<double> out(count);
    std::string word;
    for (double& x : out) {
      if (!(in >> word)) fail("'" + key + "' has fewer numbers than its count");
      x = parse(word, key);
    }
    return out;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(file_ + ": the record ending at line " + std::to_string(line_) + ": " + what);
  }

 private:
  double parse(const std::string& word, const std::string& key) const {
    char* end = nullptr;
    const double x = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0') fail("'" + key + "' is not a number: '" + word + "'");
    return x;
  }
  std::string file_;
  int line_;
  std::map<std::string, std::string> values_;
};

}  // namespace

bool SuiteIdentity::sameSuiteAs(const SuiteIdentity& o) const {
  return scenario == o.scenario && split == o.split && baseline == o.baseline && runs == o.runs &&
         seed == o.seed && duration == o.duration && shards == o.shards;
}

std::string SuiteIdentity::describe() const {
  return "scenario " + scenario + ", split " + (split.empty() ? "(the scenario's)" : split) + ", baseline " +
         baseline + ", " + std::to_string(runs) + " runs from seed " + std::to_string(seed) + ", duration " +
         (duration > 0 ? std::to_string(duration) + " s" : "the scenario's") + ", " + std::to_string(shards) +
         " shards";
}

void writeSuiteHeader(std::ostream& out, const SuiteIdentity& id) {
  out << kMagic << '\n'
      << "scenario " << oneLine(id.scenario) << '\n'
      << "split " << oneLine(id.split) << '\n'
      << "baseline " << oneLine(id.baseline) << '\n'
      << "runs " << id.runs << '\n'
      << "seed " << id.seed << '\n'
      << "duration " << hex(id.duration) << '\n'
      << "shard " << id.shard << '\n'
      << "shards " << id.shards << '\n'
      << "end\n";
}

void writeSuiteRun(std::ostream& out, const SuiteRun& s) {
  const ClosedLoopResult& r = s.result;
  out << "run " << s.run << '\n' << "mpc " << s.mpc << '\n' << "run_seed " << s.seed << '\n';
  auto num = [&out](const char* key, double x) { out << key << ' ' << hex(x) << '\n'; };
  num("fell", r.fell);
  num("fell_at", r.fell_at);
  num("mean_forward_velocity", r.mean_forward_velocity);
  num("velocity_rms_error", r.velocity_rms_error);
  num("end_effector_rms_error", r.end_effector_rms_error);
  num("max_pitch", r.max_pitch);
  num("max_tilt", r.max_tilt);
  num("max_tilt_at", r.max_tilt_at);
  num("end_tilt", r.end_tilt);
  num("upright_distance", r.upright_distance);
  num("lifted_touchdowns", r.lifted_touchdowns);
  num("ticks", r.ticks);
  num("failed_ticks", r.failed_ticks);
  num("deadline_misses", r.deadline_misses);
  num("failed_at_end", r.failed_at_end);
  num("healthy", r.verdict.healthy);
  num("on_time", r.verdict.on_time);
  out << "problems " << oneLine(r.verdict.problems) << '\n';
  out << "lateness " << oneLine(r.verdict.lateness) << '\n';
  num("subsystems", static_cast<double>(r.subsystems.size()));
  num("base_owners", static_cast<double>(r.base_owners.size()));
  numbers(out, "slowest_ms", r.slowest_ms);
  numbers(out, "wall_ms", r.wall_ms);
  numbers(out, "residual", r.residual);
  numbers(out, "force_residual", r.force_residual);
  numbers(out, "node_squared", r.node_residual.squared);
  num("node_ticks", r.node_residual.ticks);
  numbers(out, "node_time", r.node_residual.time);
  num("joints", static_cast<double>(r.joints.size()));
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointHealth& h = r.joints[j];
    out << "joint_" << j << "_name " << oneLine(h.name) << '\n';
    numbers(out, ("joint_" + std::to_string(j) + "_health").c_str(),
            {h.at_limit_share, h.max_velocity_overrun, h.reversals_per_second,
             static_cast<double>(h.alternating_ticks), h.alternating_at});
  }
  out << "end\n";
}

namespace {

SuiteIdentity identityFrom(const Fields& f) {
  SuiteIdentity id;
  id.scenario = f.text("scenario");
  id.split = f.text("split");
  id.baseline = f.text("baseline");
  id.runs = f.integer("runs");
  id.seed = static_cast<unsigned>(f.integer("seed"));
  id.duration = f.number("duration");
  id.shard = f.integer("shard");
  id.shards = f.integer("shards");
  if (id.shards < 1 || id.shard < 0 || id.shard >= id.shards) f.fail("shard is not in 0..shards-1");
  return id;
}

SuiteRun runFrom(const Fields& f) {
  SuiteRun s;
  s.run = f.integer("run");
  s.mpc = f.integer("mpc");
  if (s.mpc != 0 && s.mpc != 1) f.fail("mpc is neither 0 (distributed) nor 1 (centralised)");
  s.seed = static_cast<unsigned>(f.integer("run_seed"));
  ClosedLoopResult& r = s.result;
  r.fell = f.number("fell") != 0.0;
  r.fell_at = f.number("fell_at");
  r.mean_forward_velocity = f.number("mean_forward_velocity");
  r.velocity_rms_error = f.number("velocity_rms_error");
  r.end_effector_rms_error = f.number("end_effector_rms_error");
  r.max_pitch = f.number("max_pitch");
  r.max_tilt = f.number("max_tilt");
  r.max_tilt_at = f.number("max_tilt_at");
  r.end_tilt = f.number("end_tilt");
  r.upright_distance = f.number("upright_distance");
  r.lifted_touchdowns = f.integer("lifted_touchdowns");
  r.ticks = f.integer("ticks");
  r.failed_ticks = f.integer("failed_ticks");
  r.deadline_misses = f.integer("deadline_misses");
  r.failed_at_end = f.number("failed_at_end") != 0.0;
  r.verdict.healthy = f.number("healthy") != 0.0;
  r.verdict.on_time = f.number("on_time") != 0.0;
  r.verdict.problems = f.text("problems");
  r.verdict.lateness = f.text("lateness");
  r.subsystems.assign(static_cast<std::size_t>(f.integer("subsystems")), std::string());
  r.base_owners.assign(static_cast<std::size_t>(f.integer("base_owners")), std::string());
  r.slowest_ms = f.list("slowest_ms");
  r.wall_ms = f.list("wall_ms");
  r.residual = f.list("residual");
  r.force_residual = f.list("force_residual");
  r.node_residual.squared = f.list("node_squared");
  r.node_residual.ticks = f.integer("node_ticks");
  r.node_residual.time = f.list("node_time");
  const int joints = f.integer("joints");
  for (int j = 0; j < joints; ++j) {
    JointHealth h;
    const std::string key = "joint_" + std::to_string(j);
    h.name = f.text(key + "_name");
    const std::vector<double> health = f.list(key + "_health");
    if (health.size() != 5) f.fail(key + "_health: expected 5 numbers");
    h.at_limit_share = health[0];
    h.max_velocity_overrun = health[1];
    h.reversals_per_second = health[2];
    h.alternating_ticks = static_cast<int>(health[3]);
    h.alternating_at = health[4];
    r.joints.push_back(h);
  }
  return s;
}

}  // namespace

SuiteShard readSuiteShard(std::istream& in, const std::string& file) {
  SuiteShard shard;
  std::string line;
  int number = 1;
  if (!std::getline(in, line) || line != kMagic)
    throw std::runtime_error(file + ": not a suite shard (its first line is not '" + kMagic + "')");
  // Blocks of "key value" lines, each closed by "end": the header, then one per run.
  bool header = true;
  Fields fields(file, number);
  while (std::getline(in, line)) {
    ++number;
    if (line != "end") {
      const auto space = line.find(' ');
      fields.set(line.substr(0, space), space == std::string::npos ? "" : line.substr(space + 1));
      continue;
    }
    fields.setLine(number);
    if (header)
      shard.id = identityFrom(fields);
    else
      shard.runs.push_back(runFrom(fields));
    header = false;
    fields = Fields(file, number);
  }
  if (header) throw std::runtime_error(file + ": the file ends inside its header");
  if (!fields.empty())
    throw std::runtime_error(file + ": the file ends inside a record after line " + std::to_string(number) +
                             " (a shard still running, or cut short)");
  return shard;
}

}  // namespace dwmpc::app
