#pragma once
// The pushes of a closed-loop run: seeded from the scenario's [pushes], or one given push.
#include <dwmpc/model/spatial.hpp>
#include <dwmpc/subsystems/scenario_config.hpp>
#include <vector>

namespace dwmpc {

/// A force on the trunk's centre of mass over [begin, end).
struct ScheduledPush {
  double begin = 0.0, end = 0.0;  // [s]
  Vec3 force = Vec3::Zero();      // [N] world frame
};

/// The force bound of a scenario's pushes on a robot of this mass.
double pushForceBound(const PushSettings& pushes, double robot_mass);

/// Seeded pushes: one per interval at a random time within it, uniform magnitude in
/// [0, max_force], random horizontal direction; or a single given push.
class PushSchedule {
 public:
  PushSchedule(const PushSettings& settings, double max_force, double duration, unsigned seed);
  explicit PushSchedule(const ScheduledPush& only) : pushes_{only} {}
  /// The force at time t (zero between pushes).
  Vec3 at(double t) const;
  const std::vector<ScheduledPush>& pushes() const { return pushes_; }

 private:
  std::vector<ScheduledPush> pushes_;  // in time order, not overlapping
};

}  // namespace dwmpc
