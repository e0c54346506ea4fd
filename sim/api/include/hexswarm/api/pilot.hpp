#pragma once
// The seam between the Box2D world and the reactive motion behaviours (behaviors/), as the strategy
// seam is for decisions: a pilot sees what one robot senses and where it should go, and returns the
// wheel command it wants. It never holds a b2Body; the world applies the drive's limits to what it asks.
#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "hexswarm/robots/diff_drive.hpp"

namespace hexswarm {

// Another robot within sensor range (range and bearing, as an infrared ring or the radio gives it).
struct SensedRobot {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
  double radius;
  // It holds still on purpose (exploring, waiting, failed), as its hellos say; a robot that merely
  // stopped for a moment may drive off again at any time.
  bool standing;
};

struct PilotInput {
  Eigen::Vector2d position;
  double heading;  // rad
  Twist twist;     // current (v, w)
  Eigen::Vector2d waypoint;
  bool stop_at_waypoint;  // the last waypoint of a path: arrive there slowly enough to stop
  std::span<const SensedRobot> robots;
  // Static obstacles (walls, rubble, blocked cells): the nearest point of each one within sensor range,
  // then the range-finder rays' hit points; all in world coordinates.
  std::span<const Eigen::Vector2d> obstacle_points;
};

// Why the pilot did not drive straight at full speed: where the motion level loses time against the
// grid model's one step per move.
enum class SteerReason : std::uint8_t { Cruise, Turn, Avoid, Queue, Arrive };
inline constexpr int kSteerReasons = 5;

struct PilotOutput {
  Twist twist;
  SteerReason reason = SteerReason::Cruise;
};

struct PilotParams {
  DriveLimits drive;
  double robot_radius = 0.15;
  double safety_margin = 0.03;
  double time_step = 0.05;
};

class Pilot {
 public:
  virtual ~Pilot() = default;
  // Called for every driving robot each physics step, all from one frozen snapshot (two-phase update):
  // it must not depend on the order robots are steered in.
  virtual PilotOutput steer(const PilotInput& in) const = 0;
};

}  // namespace hexswarm
