#include "hexswarm/engine/motion_run.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hexswarm/engine/locomotion.hpp"
#include "hexswarm/engine/motion_world.hpp"

namespace hexswarm {

PilotParams pilot_params(const MotionConfig& m) {
  return {DriveLimits{m.wheel_base, m.max_speed, m.max_accel}, m.robot_radius, m.safety_margin, m.time_step};
}

namespace {

// A waypoint on the way counts as passed within this share of the cell radius of its centre, so a robot
// may go round another one standing on it; the last one is reached within kArriveTolerance, at rest.
// Both grow with the bodies (see body_tolerance).
constexpr double kPassTolerance = 0.5;
constexpr double kArriveTolerance = 0.4;
// How much closer than touching a robot standing on the centre a waypoint is still passed or reached.
constexpr double kCrowdSlack = 0.1;  // cell radii

// The distance between two robots' centres that lets one pass the other, with the margin on both.
double clear_passage(const MotionConfig& m) {
  return 2 * (m.robot_radius + m.safety_margin) + kCrowdSlack * m.cell_radius;
}

// A robot standing on a cell's centre keeps every other robot's centre at least 2 (radius + margin)
// away from it (the pilot's governor sees to that), so a tolerance below that distance can never be
// met while it stands there, and the robot that needs the centre circles it for ever (the livelock
// of studies/crowd/crowd.yaml). The tolerance is never below that distance plus kCrowdSlack; the
// scenario reader keeps it inside the cell's inscribed circle (robot_radius + safety_margin at most
// 0.35 cell radii: docs/crowds.md).
double body_tolerance(double share, const MotionConfig& m) {
  return std::max(share * m.cell_radius, clear_passage(m));
}

// Making room (MotionLocomotion::make_room): how long a robot may take to step aside before it stands
// again wherever it is, and how near its spot counts as there.
constexpr double kRoomSeconds = 5;
constexpr double kRoomReached = 0.05;  // m
constexpr double kAtRest = 0.05;  // m/s
constexpr std::size_t kMaxFaults = 100;

// How faults read: "t=12.350 s: robot 3 ..." with places as "(x, y) m", to the millimetre.
std::ostringstream fault_at(double seconds) {
  std::ostringstream os;
  os.precision(3);
  os << std::fixed << "t=" << seconds << " s: ";
  return os;
}

// The obstacles of one kind, in cell radii (the units of frames).
std::vector<Outline> outlines(const std::vector<Obstacle>& obstacles, ObstacleKind kind, double cell_radius) {
  std::vector<Outline> out;
  for (const Obstacle& o : obstacles) {
    if (o.kind != kind) continue;
    Outline line;
    for (const auto& c : o.corners)
      line.emplace_back(static_cast<float>(c.x() / cell_radius), static_cast<float>(c.y() / cell_radius));
    out.push_back(std::move(line));
  }
  return out;
}

std::string metres(const Eigen::Vector2d& p) {
  std::ostringstream os;
  os.precision(3);
  os << std::fixed << "(" << p.x() << ", " << p.y() << ") m";
  return os.str();
}

class MotionLocomotion final : public Locomotion {
 public:
  MotionLocomotion(const Scenario& sc, const HexMap& map, const std::vector<CellId>& starts, const Pilot& pilot,
                   int threads)
      : sc_(sc),
        map_(map),
        layout_(sc.motion.cell_radius),
        obstacles_(static_obstacles(sc, map)),
        rubble_outlines_(outlines(obstacles_, ObstacleKind::Rubble, sc.motion.cell_radius)),
        world_(sc.motion, obstacles_, pilot, sc.seed),
        k_(sc.motion.decisions_per_step),
        physics_per_tick_(
            static_cast<int>(std::max(1L, std::lround(sc.motion.step_seconds() / (k_ * sc.motion.time_step))))),
        step_seconds_(physics_per_tick_ * k_ * sc.motion.time_step),
        pass_tolerance_(body_tolerance(kPassTolerance, sc.motion)),
        arrive_tolerance_(body_tolerance(kArriveTolerance, sc.motion)),
        passage_(clear_passage(sc.motion)),
        room_reach_(std::sqrt(3.0) / 2 * sc.motion.cell_radius - sc.motion.robot_radius - sc.motion.safety_margin),
        robots_(starts.size()) {
    world_.set_threads(threads);
    for (std::size_t r = 0; r < starts.size(); ++r) {
      world_.add_robot(layout_.centre(map.offset(starts[r])), 0.0);
      robots_[r].cell = starts[r];
    }
  }

  int ticks_per_step() const override { return k_; }

  void start(RobotId r, std::vector<CellId> path) override {
    Robot& rb = robots_[r];
    rb.path = std::move(path);
    rb.next = 0;
    rb.explore = kNoCell;
    rb.making_room = false;
    rb.leg_start = world_.time();
    steer_to_next(r);
  }

  void hold(RobotId r, CellId explore) override {
    Robot& rb = robots_[r];
    // A waiting robot is told to wait again at every decision round: stepping aside for another, it
    // goes on doing so (follow() stands it again), or it would never get out of anyone's way.
    if (rb.making_room && rb.path.empty() && explore == rb.explore) return;
    rb.path.clear();
    rb.next = 0;
    rb.explore = explore;
    rb.making_room = false;
    // An explorer must not leave its cell. Near the centre, braking cannot carry it out (it arrives at
    // rest, or rolls at most v^2 / 2a); further out, it was told to explore while still on its way
    // (re-deciding in transit), and it drives towards the centre first.
    if (explore != kNoCell && !near_centre(r, explore))
      world_.drive(r, centre(explore), true, false);
    else
      world_.halt(r);
  }

  void freeze(RobotId r) override {
    robots_[r].path.clear();
    robots_[r].explore = kNoCell;
    robots_[r].making_room = false;
    robots_[r].failed = true;
    world_.freeze(r);
  }

  void advance(Tick t) override {
    for (int s = 0; s < physics_per_tick_; ++s) {
      world_.step();
      for (RobotId r = 0; r < world_.robot_count(); ++r)
        if (world_.driving(r)) follow(r);
      make_room();
    }
    check_invariants(t);
  }

  CellId cell(RobotId r) const override { return robots_[r].cell; }
  bool arrived(RobotId r) const override { return robots_[r].path.empty(); }
  bool settled(RobotId r) const override { return !world_.driving(r); }

  Tick frame_interval(int every) const override {
    return static_cast<Tick>(std::max(1L, std::lround(every / tick_seconds())));
  }
  void place(RobotId r, RobotMark& m) const override {
    const Pose p = world_.pose(r);
    m.placed = true;
    m.x = static_cast<float>(p.position.x() / layout_.cell_radius());
    m.y = static_cast<float>(p.position.y() / layout_.cell_radius());
    m.heading = static_cast<float>(p.heading);
  }
  void decorate(Tick t, Frame& f) const override {
    f.seconds = (t + 1) * tick_seconds();
    f.robot_radius = static_cast<float>(sc_.motion.robot_radius / layout_.cell_radius());
    f.rubble = rubble_outlines_;
  }

  void finish(Tick t, RunResult& res) override {
    // A run that ran out of time with robots still on their way: where each one is stuck.
    std::vector<std::string> stranded;
    for (RobotId r = 0; r < world_.robot_count(); ++r) {
      if (!world_.driving(r)) continue;
      const Pose p = world_.pose(r);
      const Eigen::Vector2d goal = waypoint(r);
      std::ostringstream os = fault_at(t * tick_seconds());
      os << "robot " << r << " never reached its waypoint " << metres(goal) << "; it stands at " << metres(p.position)
         << ", heading " << p.heading;
      stranded.push_back(os.str());
    }
    MotionResult m;
    m.completion_seconds = t * tick_seconds();
    m.seconds_per_step = step_seconds_;
    m.time_step = sc_.motion.time_step;
    m.decisions_per_step = k_;
    const ContactCounts& c = world_.contacts();
    m.robot_robot = c.robot_robot;
    m.robot_obstacle = c.robot_obstacle;
    m.robot_wall = c.robot_wall;
    m.min_clearance = std::isfinite(world_.min_clearance()) ? world_.min_clearance() : 0.0;
    m.transit_steps = transits_;
    static const char* kNames[kSteerReasons] = {"cruise", "turn", "avoid", "queue", "arrive"};
    for (int i = 0; i < kSteerReasons; ++i) m.lost_steps[kNames[i]] = world_.lost_seconds()[i] / step_seconds_;
    m.driving_steps = world_.driving_seconds() / step_seconds_;
    m.escapes = world_.escapes();
    m.rooms_made = rooms_made_;
    for (const ContactEvent& e : world_.contact_events()) {
      std::ostringstream os = fault_at(e.time);
      os << "robot " << e.a << " touched ";
      if (e.b != kNoRobot)
        os << "robot " << e.b;
      else
        os << (e.obstacle == ObstacleKind::Wall      ? "the wall"
               : e.obstacle == ObstacleKind::Blocked ? "a blocked cell"
                                                     : "rubble");
      os << " at " << metres(e.where);
      m.faults.push_back(os.str());
    }
    m.faults.insert(m.faults.end(), invariant_faults_.begin(), invariant_faults_.end());
    if (!res.completed) m.faults.insert(m.faults.end(), stranded.begin(), stranded.end());
    if (m.faults.size() > kMaxFaults) m.faults.resize(kMaxFaults);
    m.fault_count = c.total() + invariant_fault_count_ + (res.completed ? 0 : stranded.size());
    res.motion = std::move(m);
  }

 private:
  struct Robot {
    CellId cell = kNoCell;
    std::vector<CellId> path;
    std::size_t next = 0;
    CellId explore = kNoCell;
    double leg_start = 0;
    bool failed = false;
    bool making_room = false;  // stepping aside to `room` (make_room) until room_until
    Eigen::Vector2d room = Eigen::Vector2d::Zero();
    Eigen::Vector2d room_home = Eigen::Vector2d::Zero();  // the centre of the cell it keeps meanwhile
    double room_limit = 0;                                // how far from room_home it may go meanwhile
    double room_until = 0;
  };

  double tick_seconds() const { return physics_per_tick_ * sc_.motion.time_step; }

  Eigen::Vector2d centre(CellId c) const { return layout_.centre(map_.offset(c)); }

  bool near_centre(RobotId r, CellId c) const {
    return (world_.pose(r).position - centre(c)).norm() < arrive_tolerance_;
  }

  // Where r is driving: the next cell of its path, or the centre of the cell it is to explore.
  Eigen::Vector2d waypoint(RobotId r) const {
    const Robot& rb = robots_[r];
    return rb.path.empty() ? centre(rb.explore) : centre(rb.path[rb.next]);
  }

  // The crowd protocol's second half (the first is body_tolerance). A robot that is stuck (it began an
  // escape: MotionWorld::kStuckSeconds without progress) asks the robot it senses standing still nearest
  // its straight way to the waypoint to make room, a message to a neighbour in sensor range: that one
  // steps off the way (room_spot) as far as it can while its body stays in its own cell's inscribed
  // circle (an explorer keeps its cell, not its centre), then stands again. Waiting robots and
  // explorers alike finish stepping aside (hold), and stand early rather than leave that circle on a
  // detour the pilot takes. The nearest robot would be asked in vain when it is not the one in the way
  // (a robot standing on the asker's waypoint behind a rubble piece).
  void make_room() {
    for (RobotId r : world_.stuck()) {
      const RobotId b = world_.halted_in_the_way(r, waypoint(r));  // halted: neither failed nor on a path
      if (b == kNoRobot) continue;
      Robot& other = robots_[b];
      const Eigen::Vector2d asker = world_.pose(r).position, at = world_.pose(b).position;
      const Eigen::Vector2d way = waypoint(r) - asker;
      const Eigen::Vector2d along = way.norm() > 1e-9 ? Eigen::Vector2d(way.normalized()) : Eigen::Vector2d::UnitX();
      const Eigen::Vector2d home = centre(other.cell);
      const Eigen::Vector2d room = room_spot(asker, along, at, home);
      other.making_room = true;
      other.room = room;
      other.room_home = home;
      other.room_limit = std::max(room_reach_, (at - home).norm()) + kRoomReached;
      other.room_until = world_.time() + kRoomSeconds;
      ++rooms_made_;
      world_.drive(b, room, true, false);
    }
  }

  // Where a robot standing at `at`, keeping within room_reach_ of its cell's centre `home`, steps to
  // leave a passage beside the line from `asker` along `along`: the nearest spot a passage off the line
  // on the side where it stands, or else across the line (the circle may not reach far enough on its
  // own side: a robot at its cell's edge), or else as far off the line as the circle reaches.
  Eigen::Vector2d room_spot(const Eigen::Vector2d& asker, const Eigen::Vector2d& along, const Eigen::Vector2d& at,
                            const Eigen::Vector2d& home) const {
    const Eigen::Vector2d normal(-along.y(), along.x());
    const double at_off = (at - asker).dot(normal), home_off = (home - asker).dot(normal);
    const double own = at_off >= 0 ? 1.0 : -1.0;
    if (own * at_off >= passage_) return at;
    for (const double side : {own, -own}) {
      const double lateral = side * passage_ - home_off;  // from home, across the line
      if (std::abs(lateral) > room_reach_) continue;
      const double chord = std::sqrt(room_reach_ * room_reach_ - lateral * lateral);
      const double ahead = std::clamp((at - home).dot(along), -chord, chord);
      return home + ahead * along + lateral * normal;
    }
    return home + (home_off >= 0 ? 1.0 : -1.0) * room_reach_ * normal;
  }

  void steer_to_next(RobotId r) {
    const Robot& rb = robots_[r];
    world_.drive(r, waypoint(r), rb.next + 1 == rb.path.size());
  }

  // After a physics step: which cell the body is in, and whether it reached its waypoint.
  void follow(RobotId r) {
    Robot& rb = robots_[r];
    const Pose p = world_.pose(r);
    const Offset o = layout_.cell_at(p.position);
    if (map_.contains(o)) rb.cell = map_.id(o);
    if (rb.making_room) {
      const bool there = (p.position - rb.room).norm() < kRoomReached && std::abs(world_.twist(r).x()) < kAtRest;
      // The pilot may take it round something on the way: it stands where it would leave the circle it
      // may stand in, or get further out than it stood (braking then carries it v^2 / 2a further).
      const bool leaving = (p.position - rb.room_home).norm() > rb.room_limit;
      if (there || leaving || world_.time() >= rb.room_until) {
        rb.making_room = false;
        world_.halt(r);
      }
      return;
    }
    if (rb.path.empty()) {  // an explorer on its way to the centre of its cell
      if (near_centre(r, rb.explore)) world_.halt(r);
      return;
    }
    // Pushed on into the next cell of the path already: that one is the waypoint now (the body must be
    // told, or it would circle the one it skipped for ever).
    if (rb.next + 1 < rb.path.size() && rb.cell == rb.path[rb.next + 1]) {
      ++rb.next;
      steer_to_next(r);
    }
    const bool last = rb.next + 1 == rb.path.size();
    const double d = (p.position - centre(rb.path[rb.next])).norm();
    if (!last) {
      if (d >= pass_tolerance_) return;
      record_leg(r);
      ++rb.next;
      steer_to_next(r);
      return;
    }
    if (d >= arrive_tolerance_ || std::abs(world_.twist(r).x()) >= kAtRest) return;
    record_leg(r);
    rb.path.clear();
    world_.halt(r);
  }

  void record_leg(RobotId r) {
    transits_.push_back((world_.time() - robots_[r].leg_start) / step_seconds_);
    robots_[r].leg_start = world_.time();
  }

  void check_invariants(Tick t) {
    for (RobotId r = 0; r < world_.robot_count(); ++r) {
      const Robot& rb = robots_[r];
      if (rb.failed) continue;
      const Pose p = world_.pose(r);
      const Offset o = layout_.cell_at(p.position);
      std::string fault;
      if (!map_.contains(o))
        fault = "is outside the map";
      else if (map_.blocked(map_.id(o)))
        fault = "is inside blocked cell (" + std::to_string(o.col) + ", " + std::to_string(o.row) + ")";
      else if (rb.explore != kNoCell && settled(r) && map_.id(o) != rb.explore)
        fault = "left the cell it is exploring";
      if (fault.empty()) continue;
      ++invariant_fault_count_;
      if (invariant_faults_.size() >= kMaxFaults) continue;
      std::ostringstream os = fault_at((t + 1) * tick_seconds());
      os << "robot " << r << " " << fault << " at " << metres(p.position);
      invariant_faults_.push_back(os.str());
    }
  }

  const Scenario& sc_;
  const HexMap& map_;
  MetricLayout layout_;
  std::vector<Obstacle> obstacles_;
  std::vector<Outline> rubble_outlines_;  // the rubble as frames draw it: it never moves
  MotionWorld world_;
  int k_;
  int physics_per_tick_;
  double step_seconds_;
  double pass_tolerance_;    // m
  double arrive_tolerance_;  // m
  double passage_;           // m, clear_passage
  double room_reach_;        // m: how far from its cell's centre a robot making room may stand
  std::vector<Robot> robots_;
  std::vector<double> transits_;
  std::vector<std::string> invariant_faults_;
  std::uint64_t invariant_fault_count_ = 0;
  std::uint64_t rooms_made_ = 0;
};

}  // namespace

RunResult run_motion(const Scenario& scenario, const Site& site, Strategy& strategy, const Pilot& pilot,
                     const RunOptions& options) {
  check_site_fits(scenario, site);
  MotionLocomotion locomotion(scenario, site.map, site.starts, pilot, options.threads);
  return run_mission(scenario, site.map, site.starts, strategy, locomotion, options);
}

}  // namespace hexswarm
