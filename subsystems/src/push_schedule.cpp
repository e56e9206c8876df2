#include <algorithm>
#include <cmath>
#include <dwmpc/subsystems/push_schedule.hpp>
#include <random>

namespace dwmpc {

double pushForceBound(const PushSettings& pushes, double robot_mass) {
  if (pushes.max_force > 0.0) return pushes.max_force;
  return pushes.duration > 0.0 ? pushes.max_velocity_change * robot_mass / pushes.duration : 0.0;
}

PushSchedule::PushSchedule(const PushSettings& s, double max_force, double duration, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double t0 = s.start; max_force > 0 && t0 + s.duration <= duration; t0 += s.interval) {
    const double t = t0 + u(rng) * (s.interval - s.duration);
    const double a = 2 * M_PI * u(rng), f = max_force * u(rng);
    pushes_.push_back({t, t + s.duration, Vec3(f * std::cos(a), f * std::sin(a), 0.0)});
  }
}

Vec3 PushSchedule::at(double t) const {
  auto it = std::upper_bound(pushes_.begin(), pushes_.end(), t,
                             [](double x, const ScheduledPush& p) { return x < p.begin; });
  if (it == pushes_.begin()) return Vec3::Zero();
  --it;
  return t < it->end ? it->force : Vec3::Zero();
}

}  // namespace dwmpc
