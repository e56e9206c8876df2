#pragma once
// Fault injection for the closed loop (`dwmpc sim --fault`): one subsystem's backend
// misbehaves during chosen MPC ticks, so that the control loop's handling of a failing
// solver can be tested: it returns a non-finite iterate, throws, overruns its deadline, or
// kills the process it runs in (SIGKILL: with --transport mpi, one rank dies mid-run).
#include <dwmpc/solver/solver_registry.hpp>
#include <string>

namespace dwmpc::app {

/// The target of a fault on the simulation instead of a subsystem: `plant:nan@T` makes the
/// simulated state non-finite at tick T, as a physics engine that diverged would.
inline constexpr const char* kPlantFaultTarget = "plant";

struct FaultSpec {
  enum class Kind { Nan, Throw, Late, Kill };
  std::string subsystem;  // or kPlantFaultTarget
  Kind kind = Kind::Throw;
  int first_tick = 0, last_tick = 0;  // MPC ticks, counted from 1 (the first after the start)
  std::string describe() const;       // "front throws at ticks 30-34"
  bool onPlant() const { return subsystem == kPlantFaultTarget; }
  bool activeAt(int tick) const { return tick >= first_tick && tick <= last_tick; }
};

/// Parses SUBSYSTEM:KIND@TICK or SUBSYSTEM:KIND@FIRST-LAST, KIND one of nan, throw, late,
/// kill (plant: nan only); throws std::invalid_argument saying what was expected.
FaultSpec parseFaultSpec(const std::string& text);

/// Wraps `inner` so that it misbehaves as `spec` says while *tick is in its range. `late`
/// sleeps `late_seconds` before the real step.
SolverHandle injectFault(SolverHandle inner, const FaultSpec& spec, const int* tick, double late_seconds);

}  // namespace dwmpc::app
