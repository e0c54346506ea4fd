#include "hexswarm/robots/diff_drive.hpp"

#include <Eigen/LU>
#include <algorithm>

namespace hexswarm {

DiffDrive::DiffDrive(const DriveLimits& limits) : limits_(limits) {
  const double half = limits.wheel_base / 2;
  // left = v - w * b/2, right = v + w * b/2.
  twist_to_wheels_ << 1, -half, 1, half;
  wheels_to_twist_ = twist_to_wheels_.inverse();
}

Twist DiffDrive::limit(const Twist& current, const Twist& wanted, double dt) const {
  WheelSpeeds target = to_wheels(wanted);
  const double fastest = target.cwiseAbs().maxCoeff();
  if (fastest > limits_.max_speed) target *= limits_.max_speed / fastest;
  const WheelSpeeds now = to_wheels(current);
  const double step = limits_.max_accel * dt;
  const WheelSpeeds reached = now + (target - now).cwiseMax(-step).cwiseMin(step);
  return to_twist(reached);
}

}  // namespace hexswarm
