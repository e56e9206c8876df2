#include "fault_injection.hpp"

#include <chrono>
#include <csignal>
#include <limits>
#include <stdexcept>
#include <thread>

namespace dwmpc::app {

namespace {

/// Forwards every call to the real backend but for the injected fault.
class FaultySolver : public SubsystemSolver {
 public:
  FaultySolver(SolverHandle inner, FaultSpec spec, const int* tick, double late_seconds)
      : inner_(std::move(inner)), spec_(std::move(spec)), tick_(tick), late_seconds_(late_seconds) {}
  std::string name() const override { return inner_->name(); }
  void setOptions(const SolverOptions& o) override { inner_->setOptions(o); }
  void setup(StageNlp& p) override { inner_->setup(p); }
  SolverStatus rtiStep(OcpTrajectory& w) override {
    return step(w, [&] { return inner_->rtiStep(w); });
  }
  SolverStatus solve(OcpTrajectory& w) override {
    return step(w, [&] { return inner_->solve(w); });
  }
  SolverStatus resolveStep(OcpTrajectory& w, const std::vector<VecX>& change) override {
    return step(w, [&] { return inner_->resolveStep(w, change); });
  }
  void resetWarmStart() override { inner_->resetWarmStart(); }
  void setDiagnosticSink(DiagnosticSink sink) override { inner_->setDiagnosticSink(std::move(sink)); }
  void shiftWarmStart(int nodes) override { inner_->shiftWarmStart(nodes); }
  bool dynamicsMultipliers(std::vector<VecX>& nu) const override { return inner_->dynamicsMultipliers(nu); }
  const SolverStatistics& statistics() const override { return inner_->statistics(); }

 private:
  template <typename F>
  SolverStatus step(OcpTrajectory& w, F&& real) {
    if (!spec_.activeAt(*tick_)) return real();
    switch (spec_.kind) {
      case FaultSpec::Kind::Throw:
        throw std::runtime_error("injected fault (" + spec_.describe() + ")");
      case FaultSpec::Kind::Late:
        std::this_thread::sleep_for(std::chrono::duration<double>(late_seconds_));
        return real();
      case FaultSpec::Kind::Kill:  // as the kernel ends a process that ran out of memory
        std::raise(SIGKILL);
        return real();
      case FaultSpec::Kind::Nan: {
        const SolverStatus s = real();
        if (!w.q.empty()) w.q.back().setConstant(std::numeric_limits<double>::quiet_NaN());
        return s;
      }
    }
    return real();
  }
  SolverHandle inner_;
  FaultSpec spec_;
  const int* tick_;
  double late_seconds_;
};

}  // namespace

std::string FaultSpec::describe() const {
  const char* what = onPlant()             ? "state turns nan"
                     : kind == Kind::Nan   ? "returns nan"
                     : kind == Kind::Throw ? "throws"
                     : kind == Kind::Kill  ? "kills its process"
                                           : "is late";
  const std::string ticks = first_tick == last_tick
                                ? "tick " + std::to_string(first_tick)
                                : "ticks " + std::to_string(first_tick) + "-" + std::to_string(last_tick);
  return subsystem + " " + what + " at " + ticks;
}

FaultSpec parseFaultSpec(const std::string& text) {
  const std::string expected =
      "expected SUBSYSTEM:KIND@TICK or SUBSYSTEM:KIND@FIRST-LAST with KIND nan, "
      "throw, late or kill and ticks >= 1 (e.g. front:throw@30-34; plant:nan@TICK for the "
      "simulated state), got '" +
      text + "'";
  const auto colon = text.find(':'), at = text.find('@');
  if (colon == std::string::npos || at == std::string::npos || colon == 0 || at < colon)
    throw std::invalid_argument(expected);
  FaultSpec f;
  f.subsystem = text.substr(0, colon);
  const std::string kind = text.substr(colon + 1, at - colon - 1);
  if (kind == "nan")
    f.kind = FaultSpec::Kind::Nan;
  else if (kind == "throw")
    f.kind = FaultSpec::Kind::Throw;
  else if (kind == "late")
    f.kind = FaultSpec::Kind::Late;
  else if (kind == "kill")
    f.kind = FaultSpec::Kind::Kill;
  else
    throw std::invalid_argument(expected);
  const std::string ticks = text.substr(at + 1);
  try {
    std::size_t used = 0;
    f.first_tick = std::stoi(ticks, &used);
    f.last_tick = f.first_tick;
    if (used < ticks.size()) {
      if (ticks[used] != '-') throw std::invalid_argument(expected);
      const std::string rest = ticks.substr(used + 1);
      f.last_tick = std::stoi(rest, &used);
      if (used != rest.size()) throw std::invalid_argument(expected);
    }
  } catch (const std::logic_error&) {  // stoi's invalid_argument and out_of_range
    throw std::invalid_argument(expected);
  }
  if (f.first_tick < 1 || f.last_tick < f.first_tick) throw std::invalid_argument(expected);
  if (f.onPlant() && f.kind != FaultSpec::Kind::Nan)
    throw std::invalid_argument("the plant takes only nan (plant:nan@TICK), got '" + text + "'");
  return f;
}

SolverHandle injectFault(SolverHandle inner, const FaultSpec& spec, const int* tick, double late_seconds) {
  return SolverHandle(new FaultySolver(std::move(inner), spec, tick, late_seconds),
                      [](SubsystemSolver* s) { delete s; });
}

}  // namespace dwmpc::app
