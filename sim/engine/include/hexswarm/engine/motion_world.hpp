#pragma once
// The motion level's world (docs/model.md): Box2D circle bodies driven as differential drives among static
// obstacles, with the step written as its phases: sense, steer (two-phase, from a frozen snapshot), act,
// physics, contact events. Robots are referred to by id; nothing outside holds a b2Body.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hexswarm/robots/diff_drive.hpp"
#include "hexswarm/core/hex.hpp"
#include "hexswarm/core/metric_layout.hpp"
#include "hexswarm/api/pilot.hpp"
#include "hexswarm/core/rng.hpp"
#include "hexswarm/api/scenario.hpp"

namespace hexswarm {

enum class ObstacleKind : std::uint8_t { Wall, Rubble, Blocked };

struct Obstacle {
  ObstacleKind kind;
  std::vector<Eigen::Vector2d> corners;  // convex, counter-clockwise, at most 8
};

// Everything static: a wall hexagon on every cell of the ring just outside the map (so the free space is
// exactly the union of the map's hexagons), a solid hexagon on every blocked cell, and the rubble.
// Rubble pieces sit in a cell's corner sectors, clear of the lanes from its centre to its neighbours'
// centres by a robot's width, so no passable cell is ever made unreachable. An imported map's boxes
// (motion.obstacles) count as rubble; its importer keeps them off every lane and cell's core.
std::vector<Obstacle> static_obstacles(const Scenario& s, const HexMap& map);

// The physics engines motion.engine may name, the default first: Debian's Box2D 2.4.1 and the vendored
// Box2D v3.1.1 (docs/benchmarks.md, "Box2D v3 against 2.4.1").
const std::vector<std::string>& physics_engines();

struct ContactCounts {
  std::uint64_t robot_robot = 0;
  std::uint64_t robot_obstacle = 0;  // rubble and blocked cells
  std::uint64_t robot_wall = 0;
  std::uint64_t total() const { return robot_robot + robot_obstacle + robot_wall; }
};

// One contact that began during a step: which robots (b is kNoRobot for a static obstacle), where.
struct ContactEvent {
  double time;
  RobotId a;
  RobotId b;
  ObstacleKind obstacle;  // when b is kNoRobot
  Eigen::Vector2d where;
};

struct Pose {
  Eigen::Vector2d position;
  double heading;
};

class MotionWorld {
 public:
  // `seed` feeds the robots' "escape" streams (see step()).
  MotionWorld(const MotionConfig& config, const std::vector<Obstacle>& obstacles, const Pilot& pilot,
              std::uint64_t seed);
  ~MotionWorld();
  MotionWorld(const MotionWorld&) = delete;
  MotionWorld& operator=(const MotionWorld&) = delete;

  RobotId add_robot(const Eigen::Vector2d& position, double heading);
  // Drive towards `waypoint` under the pilot; with `stop`, arrive there at rest. Without `may_escape` it
  // never takes an escape detour (an explorer keeping station must stay in its cell).
  void drive(RobotId r, const Eigen::Vector2d& waypoint, bool stop, bool may_escape = true);
  // Brake to a stand and hold still (exploring, waiting, idle).
  void halt(RobotId r);
  // A failed robot: it stops dead and stays where it is, an obstacle to the others.
  void freeze(RobotId r);

  void step();

  int robot_count() const { return static_cast<int>(robots_.size()); }
  Pose pose(RobotId r) const;
  const Twist& twist(RobotId r) const { return robots_[r].twist; }
  bool driving(RobotId r) const { return robots_[r].mode == Mode::Driving; }
  double time() const { return time_; }
  double time_step() const { return config_.time_step; }

  const ContactCounts& contacts() const { return counts_; }
  const std::vector<ContactEvent>& contact_events() const { return events_; }  // the first ones, capped
  // The smallest gap between a robot's body and another body that any robot's sensors measured.
  double min_clearance() const;
  // Robot-seconds that driving robots fell short of full speed towards their waypoint, by reason.
  const std::array<double, kSteerReasons>& lost_seconds() const { return lost_seconds_; }
  double driving_seconds() const { return driving_seconds_; }
  // Wall seconds spent in each part of step() so far: sensing, steering, applying the commands,
  // Box2D's own step, and the contact events: where a motion step's time goes, against the engine's.
  // And the bodies Box2D kept awake, summed over the steps: a robot standing still falls asleep (Box2D
  // sleeps a body at rest for half a second; applying a halted robot's zero command does not wake
  // it), so the engine's step costs what the driving robots cost.
  // With actuation_latency, sensing and steering run beside Box2D's step (see step()): then `sense` and
  // `steer` are thread-seconds, `overlapped` the wall seconds of the three together, and only `step`,
  // the whole of step(), is to be held against `box2d`.
  struct StepCensus {
    double sense = 0;
    double steer = 0;
    double act = 0;
    double box2d = 0;
    double contacts = 0;
    double overlapped = 0;
    double step = 0;
    std::uint64_t awake_body_steps = 0;
  };
  const StepCensus& census() const { return census_; }
  // Detours taken by robots that made no progress towards their waypoint for kStuckSeconds.
  std::uint64_t escapes() const;
  // The robots that began such a detour in the last step, in id order.
  const std::vector<RobotId>& stuck() const { return stuck_; }
  // Of the robots r's sensors see standing still (halted, not failed), the one nearest the straight
  // way from r to `goal` (of two as near, the nearer to r); kNoRobot if none.
  RobotId halted_in_the_way(RobotId r, const Eigen::Vector2d& goal) const;
  // Sensing and steering, each robot from the same snapshot, may run on several threads; results do
  // not depend on how many.
  void set_threads(int threads) { threads_ = std::max(1, threads); }

  // A reactive pilot can be caught in a local minimum (squeezed between rubble and a robot that stands,
  // say) and dither there for ever. A driving robot that has not come kProgress closer to its waypoint
  // for kStuckSeconds drives for kEscapeSeconds towards a point kEscapeDistance away in a direction drawn
  // from its own "escape" stream, still under the pilot's avoidance, then resumes.
  static constexpr double kStuckSeconds = 10;
  static constexpr double kProgress = 0.05;  // m
  static constexpr double kEscapeSeconds = 3;
  static constexpr double kEscapeDistance = 1.0;  // m

 private:
  enum class Mode : std::uint8_t { Driving, Halted, Frozen };
  struct Robot {
    Mode mode = Mode::Halted;
    Twist twist = Twist::Zero();
    Eigen::Vector2d waypoint = Eigen::Vector2d::Zero();
    bool stop = false;
    std::vector<SensedRobot> robots;         // as last sensed
    std::vector<RobotId> robot_ids;          // who they were, to refresh positions every step
    std::vector<Eigen::Vector2d> obstacles;  // as last sensed
    double closest = 0;                      // the nearest it has come to the waypoint since `since`
    double since = 0;
    double escape_until = -1;
    bool may_escape = true;
    bool escaped = false;  // began a detour this step
    std::uint64_t escapes = 0;
    double min_clearance = std::numeric_limits<double>::infinity();  // as its own sensors measured
    Eigen::Vector2d escape_to = Eigen::Vector2d::Zero();
  };
  void sense(RobotId r);
  // Another robot as r senses it: where it is, or, with actuation_latency, where its sensed velocity
  // takes it by the time r's command acts.
  Eigen::Vector2d ahead(RobotId other) const;
  // r's next wheel command, from its last reading (and, with actuation_latency, its pose a step on).
  void steer(RobotId r);
  void place_robots();  // buckets the robots' positions for sensing, unless they are so already
  void copy_bodies();   // after a physics step
  void refresh_neighbours(RobotId r);
  // The phases of a step (step() says their order): sensing (in full when `full`, else only the
  // neighbours' moves) and steering; the bodies driven by their commands; the engine's step, alone or with
  // the next step's sensing and steering beside it (motion.actuation_latency); the contacts it began.
  void read(RobotId r, bool full);
  void sense_and_steer(bool full);
  void act();
  void step_physics();
  void step_physics_beside_commands(bool full);
  void record_contacts();
  // Where the pilot steers r this step: its waypoint, or an escape point (see kStuckSeconds).
  Eigen::Vector2d goal(RobotId r, const Eigen::Vector2d& position, bool& stop);

  MotionConfig config_;
  const Pilot& pilot_;
  DiffDrive drive_;
  // The bodies' engine (motion.engine: sim/engine/src/physics.hpp).
  std::unique_ptr<class Physics> physics_;
  struct Proximity;
  std::unique_ptr<Proximity> proximity_;
  // The threads a step's loops are split between, made when first needed with threads_ of them.
  std::unique_ptr<class WorkerPool> pool_;
  WorkerPool& pool();
  // The bodies as of the last physics step (or as added): what sensing, steering and pose() read.
  std::vector<Eigen::Vector2d> positions_, velocities_;
  std::vector<double> headings_;
  Eigen::Matrix2d ray_turn_;  // from one range-finder ray to the next
  std::vector<Robot> robots_;
  std::vector<Twist> commanded_;
  std::vector<char> planned_;  // commanded_ holds a command steered while driving, not yet applied
  std::vector<Eigen::Vector2d> linear_;  // per robot this step: the velocity its command gives its body
  std::vector<char> awake_;              // per robot after the last step: the engine kept its body awake
  std::vector<double> shortfall_;  // per robot this step: 1 - its speed towards its waypoint / max_speed
  std::vector<SteerReason> reasons_;
  double time_ = 0;
  std::int64_t steps_ = 0;
  ContactCounts counts_;
  std::vector<ContactEvent> events_;

  std::array<double, kSteerReasons> lost_seconds_{};
  double driving_seconds_ = 0;
  StepCensus census_;
  std::uint64_t seed_;
  std::vector<RandomStream> escape_streams_;
  std::vector<RobotId> stuck_;
  int threads_ = 1;
};

}  // namespace hexswarm
