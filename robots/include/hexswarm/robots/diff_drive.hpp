#pragma once
// A differential drive: two wheels `wheel_base` apart. Forward speed v and turn rate w map to wheel
// speeds linearly, so limits are applied where they physically are, on the wheels: each wheel's speed
// is bounded by max_speed and its change per time step by max_accel * dt. The body never slips
// sideways; the motion executor removes any lateral velocity.
#include <Eigen/Core>

namespace hexswarm {

struct DriveLimits {
  double wheel_base = 0.25;                                            // m
  double max_speed = 0.5;                                              // m/s per wheel
  double max_accel = 1.0;                                              // m/s^2 per wheel
  double max_turn_rate() const { return 2 * max_speed / wheel_base; }  // rad/s, wheels opposite at full speed
};

// (v, w): forward speed in m/s and turn rate in rad/s, counter-clockwise positive.
using Twist = Eigen::Vector2d;
// (left, right) wheel speeds in m/s.
using WheelSpeeds = Eigen::Vector2d;

class DiffDrive {
 public:
  explicit DiffDrive(const DriveLimits& limits);

  WheelSpeeds to_wheels(const Twist& twist) const { return twist_to_wheels_ * twist; }
  Twist to_twist(const WheelSpeeds& wheels) const { return wheels_to_twist_ * wheels; }

  // The twist closest to `wanted` that the wheels can reach within dt from `current`. Speed limits scale
  // both wheels together, which keeps the curvature that was asked for; then each wheel's change is
  // clamped to max_accel * dt.
  Twist limit(const Twist& current, const Twist& wanted, double dt) const;

  const DriveLimits& limits() const { return limits_; }

 private:
  DriveLimits limits_;
  Eigen::Matrix2d twist_to_wheels_;
  Eigen::Matrix2d wheels_to_twist_;
};

}  // namespace hexswarm
