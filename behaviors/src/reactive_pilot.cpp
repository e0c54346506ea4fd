#include "hexswarm/behaviors/reactive_pilot.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "hexswarm/api/registry.hpp"

namespace hexswarm {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Steering constants, in units of the robot's own speed and seconds.
constexpr double kHorizon = 3.0;                // s: collisions further ahead than this cost nothing
constexpr double kUrgency = 0.6;                // cost of a collision 1 s ahead, against a full-speed deviation of 1
constexpr double kDeviationCost = 0.5;          // weight of the deviation from the preferred velocity
constexpr double kTurnCost = 0.3;               // cost of a half turn away from the current heading
constexpr double kLeftCost = 0.03;              // the right-hand preference
constexpr double kSlideRange = 0.3;             // m: bodies closer than this offer a sliding direction
constexpr double kSlideOutward = 0.1;           // rad a sliding direction leans away from the body
constexpr double kWaitAtStandingCost = 1.0;     // see the zero-velocity candidate
constexpr double kAtRest = 0.05;                // m/s
constexpr double kTurnGain = 3.0;               // 1/s: turn rate per radian of heading error
constexpr double kDriveWhileTurning = kPi / 3;  // beyond this heading error the robot turns on the spot
// A turn by `angle` (counter-clockwise) and by -angle, as matrices: Eigen's Rotation2D computes its sine
// and cosine again at every use, and a steer applies some thirty of them.
struct Turn {
  explicit Turn(double angle)
      : left(Eigen::Rotation2Dd(angle).toRotationMatrix()), right(Eigen::Rotation2Dd(-angle).toRotationMatrix()) {}
  // Evaluated before anything scales them (Eigen would fold a scalar into the product).
  Vector2d left_of(const Vector2d& v) const { return left * v; }
  Vector2d right_of(const Vector2d& v) const { return right * v; }
  Eigen::Matrix2d left, right;
};
// Candidate directions either side of the waypoint's, at 15, 30, 45, 60, 90, 120 and 150 degrees (and
// straight ahead and straight back).
const std::array<Turn, 7> kTurns{Turn(kPi / 12), Turn(kPi / 6),     Turn(kPi / 4),     Turn(kPi / 3),
                                 Turn(kPi / 2),  Turn(2 * kPi / 3), Turn(5 * kPi / 6)};
// A sliding direction: a quarter turn from the closest body's bearing, leaning away from it.
const Turn kSlide(kPi / 2 + kSlideOutward);

double wrap(double a) { return std::remainder(a, 2 * kPi); }

// Something sensed (a robot, or an obstacle point), prepared once per step for everything that looks at
// it: where it is from the robot (w), its velocity, |w|^2 - reach^2 with the radii summed in reach, the
// gap between the bodies, the direction to it (zero when they coincide) and the share of the gap that
// is this robot's (the whole gap to what stands still on purpose, half the gap to a driving robot).
struct Sensed {
  Vector2d w;
  Vector2d v;
  double c;
  double gap;
  Vector2d dir;
  double share;
  bool at_rest;  // an obstacle, or a robot not moving now
};

// Smallest t >= 0 at which the robot moving at u touches `o`; infinity when they never meet. Discs that
// already overlap (within the safety margin) meet now if they close in, and never if they draw apart:
// moving out of the margin must stay possible.
double time_to_contact(const Vector2d& u, const Sensed& o) {
  const Vector2d d = u - o.v;
  const double a = d.squaredNorm(), b = o.w.dot(d), c = o.c;
  if (c <= 0) return b > 0 ? 0 : kInf;
  if (b <= 0 || a <= 0) return kInf;
  const double disc = b * b - a * c;
  if (disc < 0) return kInf;
  return (b - std::sqrt(disc)) / a;
}

Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

// The governor's speed limit for driving along the unit vector h: the robot can still brake to a stop
// within its share of every gap ahead, v dt + v^2 / (2 a) <= free.
double allowed_speed(const std::vector<Sensed>& gaps, const Vector2d& h, double accel, double dt) {
  double free = kInf;
  for (const Sensed& g : gaps) {
    const double c = g.dir.isZero() ? 1.0 : h.dot(g.dir);
    if (c > 0) free = std::min(free, g.share / c);
  }
  return free == kInf ? kInf : accel * (-dt + std::sqrt(dt * dt + 2 * free / accel));
}

// Full speed, or, towards the last waypoint, the speed from which braking stops the robot on it.
double preferred_speed(const PilotInput& in, double dist, const DriveLimits& drive) {
  if (!in.stop_at_waypoint) return drive.max_speed;
  return std::min(drive.max_speed, std::sqrt(2 * drive.max_accel * std::max(0.0, dist - 0.01)));
}

// Every sensed robot and obstacle point, prepared once for what looks at it; `own` is the robot's radius
// with its safety margin.
void sense(const PilotInput& in, double own, std::vector<Sensed>& sensed) {
  sensed.clear();
  for (const SensedRobot& o : in.robots) {
    const Vector2d w = o.position - in.position;
    const double d = w.norm(), gap = d - own - o.radius;
    sensed.push_back({w, o.velocity, w.squaredNorm() - (own + o.radius) * (own + o.radius), gap,
                      d > 0 ? Vector2d(w / d) : Vector2d::Zero(), std::max(0.0, gap) / (o.standing ? 1 : 2),
                      o.velocity.norm() < kAtRest});
  }
  for (const Vector2d& q : in.obstacle_points) {
    const Vector2d w = q - in.position;
    const double d = w.norm(), gap = d - own;
    sensed.push_back({w, Vector2d::Zero(), w.squaredNorm() - own * own, gap, d > 0 ? Vector2d(w / d) : Vector2d::Zero(),
                      std::max(0.0, gap), true});
  }
}

// Where the robot wants to go: at `speed` along the unit `goal_dir`, from its heading `heading_dir`.
struct Preference {
  double speed;
  Vector2d goal_dir, heading_dir, preferred;
};

// Steering: the best of the candidate velocities, scored against the preference and the sensed bodies.
Vector2d choose_velocity(const Preference& want, const std::vector<Sensed>& sensed, double vmax) {
  Vector2d best = Vector2d::Zero();
  double best_cost = kInf;
  auto score = [&](const Vector2d& u, double side, double extra = 0.0) {
    // Progress towards the waypoint forgone, and the deviation from the preferred velocity: waiting
    // costs as much as a detour, so a robot goes round a robot that stands in its way.
    double cost = (want.speed - u.dot(want.goal_dir)) / vmax + kDeviationCost * (u - want.preferred).norm() / vmax;
    // Turning away from the heading: (1 - cos) / 2 grows from 0 straight ahead to 1 straight behind.
    if (const double n = u.norm(); n > 0) cost += kTurnCost * (1 - u.dot(want.heading_dir) / n) / 2;
    if (side > 0) cost += kLeftCost;
    cost += extra;
    // The urgency of the soonest contact only adds: a candidate that is no better than the best one is
    // dropped as soon as that shows, without looking at everything it would meet.
    const double base = cost;
    double ttc = kInf;
    for (const Sensed& o : sensed) {
      if (cost >= best_cost) return;
      ttc = std::min(ttc, time_to_contact(u, o));
      if (ttc < kHorizon) cost = base + kUrgency / std::max(ttc, 1e-3);
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = u;
    }
  };
  if (sensed.empty()) return want.preferred;  // nothing in sensor range: straight on
  // The closest body (a robot, or an obstacle point) within kSlideRange of touching.
  const Sensed* nearest = nullptr;
  for (const Sensed& o : sensed)
    if (o.gap < (nearest ? nearest->gap : kSlideRange)) nearest = &o;
  // Queueing behind a robot that moves gets somewhere; waiting at one that stands (it may be exploring
  // for a long while, or have nothing left to do) never does: then going round is worth backing off.
  score(Vector2d::Zero(), 0, nearest && nearest->at_rest ? kWaitAtStandingCost : 0.0);
  for (const double fraction : {1.0, 0.5}) {
    const double s = std::max(want.speed, 0.2 * vmax) * fraction;
    score(s * want.goal_dir, 0);
    for (const Turn& turn : kTurns) {
      score(s * turn.right_of(want.goal_dir), -1);  // clockwise: the right-hand side
      score(s * turn.left_of(want.goal_dir), 1);
    }
    score(-s * want.goal_dir, 0);
    // Sliding along whatever is closest: a robot pressed against a body that stands between it and its
    // waypoint has no other way round when every fixed direction closes in on that body.
    if (nearest) {
      const Vector2d bearing = nearest->w.normalized();
      score(s * kSlide.right_of(bearing), -1);
      score(s * kSlide.left_of(bearing), 1);
    }
  }
  return best;
}

// Why the robot drives as it does, for the counters: `allowed` is the governor's limit, `v` the speed
// asked, `error` the heading error, `deviation` the chosen direction's from the waypoint's.
SteerReason reason_for(double allowed, double v, double chosen_speed, double speed, double deviation, double error,
                       double vmax) {
  if (allowed < v && allowed < 0.1 * vmax) return SteerReason::Queue;
  if (allowed < v || deviation > kPi / 36 || chosen_speed < speed * 0.99)
    return chosen_speed < 1e-9 && speed > 1e-9 ? SteerReason::Queue : SteerReason::Avoid;
  if (speed < vmax * 0.99) return SteerReason::Arrive;
  if (std::abs(error) > kPi / 18) return SteerReason::Turn;
  return SteerReason::Cruise;
}

}  // namespace

PilotOutput ReactivePilot::steer(const PilotInput& in) const {
  const double vmax = p_.drive.max_speed, dt = p_.time_step;
  const Vector2d to = in.waypoint - in.position;
  const double dist = to.norm();
  // Preferred velocity: at the waypoint, slowing down to stop on it when it is the last one.
  const double speed = preferred_speed(in, dist, p_.drive);
  const double goal_angle = dist > 1e-9 ? std::atan2(to.y(), to.x()) : in.heading;
  const Vector2d goal_dir = unit(goal_angle);
  const Vector2d heading_dir = unit(in.heading);
  const Preference want{speed, goal_dir, heading_dir, speed * goal_dir};

  thread_local std::vector<Sensed> sensed;
  sense(in, p_.robot_radius + p_.safety_margin, sensed);
  Vector2d best = choose_velocity(want, sensed, vmax);
  if (best.squaredNorm() > want.preferred.squaredNorm()) best = best.normalized() * speed;

  // From the chosen velocity to a twist: turn towards it, drive only while roughly facing it.
  const double chosen_speed = best.norm();
  const double chosen_angle = chosen_speed > 1e-9 ? std::atan2(best.y(), best.x()) : 0.0;
  const double error = chosen_speed > 1e-9 ? wrap(chosen_angle - in.heading) : 0.0;

  const double max_turn = p_.drive.max_turn_rate();
  const double w = std::clamp(kTurnGain * error, -max_turn, max_turn);
  double v = std::abs(error) < kDriveWhileTurning ? chosen_speed * std::cos(error) : 0.0;

  // Governor: the distance it may still cover along its heading, within its share of every gap, is
  // enough to brake to a stop within.
  const double accel = p_.drive.max_accel;
  const double now_allowed = allowed_speed(sensed, heading_dir, accel, dt);
  // The limit for turning at `turn` during the step: along the heading now and along where it ends.
  const auto limit_turning = [&](double turn) {
    return std::min(now_allowed, allowed_speed(sensed, unit(in.heading + turn * dt), accel, dt));
  };
  const double allowed = limit_turning(w);
  const DiffDrive drive(p_.drive);

  const double deviation = chosen_speed > 1e-9 ? std::abs(wrap(chosen_angle - goal_angle)) : kPi;
  const SteerReason reason = reason_for(allowed, v, chosen_speed, speed, deviation, error, vmax);
  // Braking comes first. The wheels' acceleration limits couple v and w: a wheel that must speed up for a
  // new turn rate slows the braking down. When the turn asked for would keep the robot faster than its
  // limit, it keeps the current turn rate (both wheels then brake alike), or stops turning; failing all,
  // it takes whichever brakes hardest.
  Twist out(0, 0);
  double slowest = kInf;
  for (const double turn : {w, in.twist.y(), 0.0}) {
    const double limit = turn == w ? allowed : turn == 0 ? now_allowed : limit_turning(turn);  // w, 0: known
    const Twist ask(std::min(v, limit), turn);
    const double reached = drive.limit(in.twist, ask, dt).x();
    if (reached <= limit + 1e-9) return {ask, reason};
    if (reached < slowest) {
      slowest = reached;
      out = ask;
    }
  }
  return {out, reason};
}

PilotOutput StraightPilot::steer(const PilotInput& in) const {
  const Vector2d to = in.waypoint - in.position;
  const double dist = to.norm();
  const double speed = preferred_speed(in, dist, p_.drive);
  const double error = dist > 1e-9 ? wrap(std::atan2(to.y(), to.x()) - in.heading) : 0.0;
  const double max_turn = p_.drive.max_turn_rate();
  const double v = std::abs(error) < kDriveWhileTurning ? speed * std::cos(error) : 0.0;
  return {Twist(v, std::clamp(kTurnGain * error, -max_turn, max_turn)),
          std::abs(error) > kPi / 18 ? SteerReason::Turn : SteerReason::Cruise};
}

PilotInfo reactive_info() {
  return {"reactive", "waypoint following with obstacle avoidance and a safety governor",
          [](const PilotParams& p) { return std::make_unique<ReactivePilot>(p); }};
}

PilotInfo straight_info() {
  return {"none", "drives straight at the waypoint without avoidance: what avoidance buys",
          [](const PilotParams& p) { return std::make_unique<StraightPilot>(p); }};
}

}  // namespace hexswarm
