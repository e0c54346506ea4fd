#include "hexswarm/engine/motion_world.hpp"

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "hexswarm/core/rng.hpp"
#include "physics.hpp"
#include "proximity.hpp"
#include "worker_pool.hpp"

namespace hexswarm {
namespace {

constexpr double kPi = std::numbers::pi;
// Fixture tags: a robot's is its id + 1; a static fixture's is kStaticTag + its ObstacleKind.
constexpr std::uintptr_t kStaticTag = std::uintptr_t{1} << 40;
constexpr std::size_t kMaxEvents = 100;

b2Vec2 to_b2(const Eigen::Vector2d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
Eigen::Vector2d from_b2(const b2Vec2& v) { return {v.x, v.y}; }

// A rubble piece in one of the cell's six corner sectors (each between two centre-to-neighbour lanes,
// which leave the centre 30 degrees either side of the corner's direction).
Obstacle rubble_piece(const MetricLayout& layout, Offset cell, const MotionConfig& m, RandomStream& rng) {
  const double R = m.cell_radius;
  const double reach = 0.72 * R;  // distance of the piece's centre from the cell centre
  // Clear of both lanes by a robot's radius and the safety margin, plus 2% of R for the polygon skin.
  const double size = std::min(0.12 * R, reach * 0.5 - m.robot_radius - m.safety_margin - 0.02 * R);
  const int sector = static_cast<int>(rng.uniform_int(0, 5));
  const double towards = kPi / 2 + kPi / 3 * sector;  // corner directions: +y, then every 60 degrees
  const Eigen::Vector2d c = layout.centre(cell) + reach * Eigen::Vector2d(std::cos(towards), std::sin(towards));
  const int n = static_cast<int>(rng.uniform_int(3, 6));
  const double phase = rng.uniform() * 2 * kPi;
  Obstacle o{ObstacleKind::Rubble, {}};
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * kPi * i / n;
    const double radius = size * (0.6 + 0.4 * rng.uniform());
    o.corners.push_back(c + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return o;
}

Obstacle hexagon(const MetricLayout& layout, Offset cell, ObstacleKind kind) {
  const auto corners = layout.corners(cell);
  return {kind, {corners.begin(), corners.end()}};
}

}  // namespace

std::vector<Obstacle> static_obstacles(const Scenario& s, const HexMap& map) {
  const MetricLayout layout(s.motion.cell_radius);
  std::vector<Obstacle> out;
  for (int row = -1; row <= map.height(); ++row)
    for (int col = -1; col <= map.width(); ++col)
      if (!map.contains({col, row})) out.push_back(hexagon(layout, {col, row}, ObstacleKind::Wall));
  for (CellId c = 0; c < map.cell_count(); ++c)
    if (map.blocked(c)) out.push_back(hexagon(layout, map.offset(c), ObstacleKind::Blocked));
  std::vector<char> rubble(static_cast<std::size_t>(map.cell_count()), 0);
  for (const Offset& o : s.motion.rubble) rubble[map.id(o)] = 1;
  for (CellId c = 0; c < map.cell_count(); ++c) {
    if (map.blocked(c)) continue;
    RandomStream rng(s.seed, "rubble", static_cast<std::uint64_t>(c));
    if (rubble[c] || rng.chance(s.motion.rubble_density))
      out.push_back(rubble_piece(layout, map.offset(c), s.motion, rng));
  }
  for (const auto& [x0, y0, x1, y1] : s.motion.obstacles)
    out.push_back({ObstacleKind::Rubble, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}});
  return out;
}

// Applying the commands and copying the bodies cost a few dozen nanoseconds a robot: below this many
// robots (some 40 µs of work, ten times what waking a thread costs on an idle core) splitting them
// saves little, and it costs far more when other processes hold the cores (ctest -j2 ran 2.7 times as
// long with every loop split).
constexpr int kSplitBodies = 1024;

// Sensing and steering cost about a microsecond a robot: split between threads they pay off from about
// 150 robots on (hexswarm_bench_motion N 60 1 THREADS 0 0 on the 2-core VM: 40 robots 1,142x real time
// on one thread against 888x on two, 100 robots 496x against 441x, 200 robots 260x against 303x). Beside
// Box2D's step (actuation latency 1) the second thread pays off from fewer, and is not gated.
constexpr int kSplitSensing = 128;

struct MotionWorld::Proximity {
  StaticShapes statics;
  RobotBuckets robots;
  bool placed = false;  // the robots' buckets hold the positions of now
};

MotionWorld::MotionWorld(const MotionConfig& config, const std::vector<Obstacle>& obstacles, const Pilot& pilot,
                         std::uint64_t seed)
    : config_(config),
      pilot_(pilot),
      drive_(DriveLimits{config.wheel_base, config.max_speed, config.max_accel}),
      physics_(make_physics(config.engine)),
      proximity_(std::make_unique<Proximity>(
          Proximity{StaticShapes(obstacles, config.sensor_range), RobotBuckets(config.sensor_range + config.robot_radius)})),
      ray_turn_(Eigen::Rotation2Dd(2 * kPi / std::max(1, config.rays)).toRotationMatrix()),
      seed_(seed) {
  for (const Obstacle& o : obstacles) physics_->add_static(o.corners, kStaticTag + static_cast<std::uintptr_t>(o.kind));
}

MotionWorld::~MotionWorld() = default;

WorkerPool& MotionWorld::pool() {
  if (!pool_ || pool_->size() != threads_) pool_ = std::make_unique<WorkerPool>(threads_);
  return *pool_;
}

RobotId MotionWorld::add_robot(const Eigen::Vector2d& position, double heading) {
  const auto id = static_cast<RobotId>(robots_.size());
  physics_->add_robot(position, heading, config_.robot_radius, static_cast<std::uintptr_t>(id) + 1);
  const BodyState body = physics_->state(id);
  positions_.push_back(body.position);
  velocities_.push_back(Eigen::Vector2d::Zero());
  headings_.push_back(body.heading);
  proximity_->placed = false;
  robots_.emplace_back();
  commanded_.push_back(Twist::Zero());
  planned_.push_back(0);
  reasons_.push_back(SteerReason::Cruise);
  escape_streams_.emplace_back(seed_, "escape", static_cast<std::uint64_t>(id));
  return id;
}

void MotionWorld::drive(RobotId r, const Eigen::Vector2d& waypoint, bool stop, bool may_escape) {
  Robot& rb = robots_[r];
  if (rb.mode == Mode::Frozen) return;
  if (rb.mode != Mode::Driving) {  // it starts from fresh readings
    place_robots();
    sense(r);
  }
  if (rb.mode != Mode::Driving || rb.waypoint != waypoint) {
    rb.closest = std::numeric_limits<double>::infinity();
    rb.since = time_;
    rb.escape_until = -1;
  }
  rb.mode = Mode::Driving;
  rb.waypoint = waypoint;
  rb.stop = stop;
  rb.may_escape = may_escape;
}

Eigen::Vector2d MotionWorld::goal(RobotId r, const Eigen::Vector2d& position, bool& stop) {
  Robot& rb = robots_[r];
  stop = rb.stop;
  if (time_ < rb.escape_until) {
    stop = false;
    return rb.escape_to;
  }
  const double d = (rb.waypoint - position).norm();
  if (d < rb.closest - kProgress) {
    rb.closest = d;
    rb.since = time_;
  } else if (rb.may_escape && time_ - rb.since > kStuckSeconds) {
    const double a = escape_streams_[r].uniform() * 2 * kPi;
    rb.escape_to = position + kEscapeDistance * Eigen::Vector2d(std::cos(a), std::sin(a));
    rb.escape_until = time_ + kEscapeSeconds;
    rb.closest = std::numeric_limits<double>::infinity();
    rb.since = rb.escape_until;
    ++rb.escapes;
    rb.escaped = true;
    stop = false;
    return rb.escape_to;
  }
  return rb.waypoint;
}

void MotionWorld::halt(RobotId r) {
  if (robots_[r].mode != Mode::Frozen) robots_[r].mode = Mode::Halted;
  planned_[r] = 0;
}

void MotionWorld::freeze(RobotId r) {
  robots_[r].mode = Mode::Frozen;
  robots_[r].twist = Twist::Zero();
  physics_->freeze(r);
  velocities_[r] = Eigen::Vector2d::Zero();
}

Pose MotionWorld::pose(RobotId r) const { return {positions_[r], headings_[r]}; }

Eigen::Vector2d MotionWorld::ahead(RobotId other) const {
  if (config_.actuation_latency == 0) return positions_[other];
  return positions_[other] + config_.time_step * velocities_[other];
}

void MotionWorld::place_robots() {
  if (std::exchange(proximity_->placed, true)) return;
  proximity_->robots.place(positions_);
}

void MotionWorld::copy_bodies() {
  const int n = robot_count();
  awake_.resize(static_cast<std::size_t>(n));
  pool().for_each(n, threads_ > 1 && n >= kSplitBodies, [&](int r) {
    const BodyState b = physics_->state(r);
    positions_[r] = b.position;
    velocities_[r] = b.velocity;
    headings_[r] = b.heading;
    awake_[r] = b.awake;
  });
  for (const char a : awake_) census_.awake_body_steps += a ? 1 : 0;
  proximity_->placed = false;
}

// The robots in the buckets around it, by range and bearing; then every static shape whose box meets
// the sensor's square: its nearest point (a distance query) and each ray's hit (one raycast per ray).
// Everything from the copy of the bodies made after the last physics step, never from the b2World.
void MotionWorld::sense(RobotId r) {
  Robot& rb = robots_[r];
  const Eigen::Vector2d here = positions_[r];
  const b2Vec2 p = to_b2(here);  // exact: the copy was a float
  const auto range = static_cast<float>(config_.sensor_range);
  rb.robots.clear();
  rb.robot_ids.clear();
  rb.obstacles.clear();
  const double own = config_.robot_radius;
  const double body_radius = static_cast<float>(config_.robot_radius);  // as the b2CircleShape holds it
  proximity_->robots.near(here, [&](RobotId other) {
    if (other == r) return;
    const double dist = (positions_[other] - here).norm();
    if (dist > config_.sensor_range + body_radius) return;
    rb.min_clearance = std::min(rb.min_clearance, dist - own - body_radius);
    rb.robot_ids.push_back(other);
    rb.robots.push_back({ahead(other), velocities_[other], body_radius, robots_[other].mode != Mode::Driving});
  });
  // Per ray, the nearest hit so far as a fraction of the range (rays <= 360, from the scenario's bounds).
  std::array<float, 360> ray_hit;
  std::array<Eigen::Vector2d, 360> ray_dir;
  // Ray k points at heading + k * 2 pi / rays: the first by trigonometry, the others by rotating it.
  const double heading = headings_[r];
  Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
  for (int k = 0; k < config_.rays; ++k) {
    ray_dir[k] = dir;
    ray_hit[k] = 1.0f;
    dir = ray_turn_ * dir;
  }
  b2CircleShape probe;  // a point, for distance queries
  probe.m_radius = 0;
  probe.m_p = p;
  const b2Transform identity(b2Vec2(0, 0), b2Rot(0));
  const StaticShapes& statics = proximity_->statics;
  for (const std::int32_t i : statics.near(here)) {
    const b2AABB& box = statics.box(i);
    if (box.lowerBound.x > p.x + range || box.upperBound.x < p.x - range || box.lowerBound.y > p.y + range ||
        box.upperBound.y < p.y - range)
      continue;
    b2DistanceInput in;
    in.proxyA.Set(&statics.shape(i), 0);
    in.proxyB.Set(&probe, 0);
    in.transformA.SetIdentity();
    in.transformB.SetIdentity();
    in.useRadii = true;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput out;
    b2Distance(&out, &cache, &in);
    if (out.distance <= range) {
      rb.min_clearance = std::min(rb.min_clearance, static_cast<double>(out.distance) - own);
      rb.obstacles.push_back(from_b2(out.pointA));
    }
    const Eigen::Vector2d c = statics.centre(i) - here;
    const double reach = statics.reach(i), reach2 = reach * reach, c2 = c.squaredNorm();
    for (int k = 0; k < config_.rays; ++k) {
      const double along = c.dot(ray_dir[k]);
      if (along < -reach || c2 - along * along > reach2) continue;  // it passes the shape's circle by
      b2RayCastInput ray;
      ray.p1 = p;
      ray.p2 = p + range * to_b2(ray_dir[k]);
      ray.maxFraction = ray_hit[k];
      b2RayCastOutput hit;
      if (statics.shape(i).RayCast(&hit, ray, identity, 0)) ray_hit[k] = hit.fraction;
    }
  }
  for (int k = 0; k < config_.rays; ++k)
    if (ray_hit[k] < 1.0f) rb.obstacles.push_back(here + ray_hit[k] * config_.sensor_range * ray_dir[k]);
}

// Between full readings, the robots already in view are tracked (their bearing changes every step);
// static obstacle points do not move.
void MotionWorld::refresh_neighbours(RobotId r) {
  Robot& rb = robots_[r];
  for (std::size_t i = 0; i < rb.robot_ids.size(); ++i) {
    rb.robots[i].position = ahead(rb.robot_ids[i]);
    rb.robots[i].velocity = velocities_[rb.robot_ids[i]];
    rb.robots[i].standing = robots_[rb.robot_ids[i]].mode != Mode::Driving;
  }
}

double MotionWorld::min_clearance() const {
  double m = std::numeric_limits<double>::infinity();
  for (const Robot& rb : robots_) m = std::min(m, rb.min_clearance);
  return m;
}

RobotId MotionWorld::halted_in_the_way(RobotId r, const Eigen::Vector2d& goal) const {
  const Robot& rb = robots_[r];
  RobotId best = kNoRobot;
  double best_way = std::numeric_limits<double>::infinity(), best_d = best_way;
  const Eigen::Vector2d here = pose(r).position, way = goal - here;
  const double length2 = way.squaredNorm();
  for (std::size_t i = 0; i < rb.robot_ids.size(); ++i) {
    if (robots_[rb.robot_ids[i]].mode != Mode::Halted) continue;
    const Eigen::Vector2d off = rb.robots[i].position - here;
    const double t = length2 > 0 ? std::clamp(off.dot(way) / length2, 0.0, 1.0) : 0.0;
    const double from_way = (off - t * way).norm(), d = off.norm();
    if (from_way < best_way || (from_way == best_way && d < best_d)) {
      best_way = from_way;
      best_d = d;
      best = rb.robot_ids[i];
    }
  }
  return best;
}

std::uint64_t MotionWorld::escapes() const {
  std::uint64_t e = 0;
  for (const Robot& rb : robots_) e += rb.escapes;
  return e;
}

void MotionWorld::steer(RobotId r) {
  Robot& rb = robots_[r];
  Pose p = pose(r);
  if (config_.actuation_latency > 0) {
    // The command will act a step from now: steer from where the one acting now takes the robot.
    p.position += config_.time_step * rb.twist.x() * Eigen::Vector2d(std::cos(p.heading), std::sin(p.heading));
    p.heading += config_.time_step * rb.twist.y();
  }
  bool stop = false;
  const Eigen::Vector2d to = goal(r, p.position, stop);
  const PilotOutput out = pilot_.steer({p.position, p.heading, rb.twist, to, stop, rb.robots, rb.obstacles});
  commanded_[r] = drive_.limit(rb.twist, out.twist, config_.time_step);
  reasons_[r] = out.reason;
  planned_[r] = 1;
}

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

void MotionWorld::read(RobotId r, bool full) {
  if (full)
    sense(r);
  else
    refresh_neighbours(r);
}

void MotionWorld::sense_and_steer(bool full) {
  // Sense, then steer: every robot from the same snapshot of the world, every command before any is
  // applied. Each iteration writes only its own robot's state, so threads cannot change the results;
  // the two are separate loops so that the census can tell them apart.
  const int n = robot_count();
  const bool split = threads_ > 1 && n >= kSplitSensing;
  auto phase = Clock::now();
  pool().for_each(n, split, [&](RobotId r) {
    if (robots_[r].mode == Mode::Driving) read(r, full);
  });
  census_.sense += seconds_since(phase);
  phase = Clock::now();
  pool().for_each(n, split, [&](RobotId r) {
    if (robots_[r].mode == Mode::Driving) steer(r);
  });
  census_.steer += seconds_since(phase);
}

void MotionWorld::act() {
  // The body moves along its heading only (no lateral slip). A halted robot brakes; so does a driving
  // one that has no command yet (with actuation_latency, for the step after it was told to go). Each
  // robot touches only its own body; the time lost is summed afterwards, in id order.
  const auto phase = Clock::now();
  const int n = robot_count();
  const double dt = config_.time_step;
  shortfall_.assign(static_cast<std::size_t>(n), -1.0);
  linear_.resize(static_cast<std::size_t>(n));
  pool().for_each(n, threads_ > 1 && n >= kSplitBodies, [&](RobotId r) {
    Robot& rb = robots_[r];
    if (rb.mode == Mode::Frozen) return;
    const bool planned = rb.mode == Mode::Driving && planned_[r];
    if (!planned) reasons_[r] = SteerReason::Turn;  // getting under way
    rb.twist = planned ? commanded_[r] : drive_.limit(rb.twist, Twist::Zero(), dt);
    planned_[r] = 0;
    const double heading = headings_[r];
    const Eigen::Vector2d h(std::cos(heading), std::sin(heading));
    linear_[r] = rb.twist.x() * h;
    if (rb.mode != Mode::Driving) return;
    const Eigen::Vector2d to = rb.waypoint - positions_[r];
    const double towards = to.norm() > 1e-9 ? rb.twist.x() * h.dot(to.normalized()) : config_.max_speed;
    shortfall_[r] = std::max(0.0, 1.0 - towards / config_.max_speed);
  });
  // The engine takes the commands from one thread (v3 wakes a sleeping body's island when it is given a
  // velocity, which changes the world).
  for (RobotId r = 0; r < n; ++r)
    if (robots_[r].mode != Mode::Frozen) physics_->set_velocity(r, linear_[r], robots_[r].twist.y());
  for (RobotId r = 0; r < n; ++r) {
    if (shortfall_[r] < 0) continue;  // not driving
    lost_seconds_[static_cast<int>(reasons_[r])] += shortfall_[r] * dt;
    driving_seconds_ += dt;
  }
  census_.act += seconds_since(phase);
}

void MotionWorld::step_physics() {
  const auto phase = Clock::now();
  physics_->step(config_.time_step);
  census_.box2d += seconds_since(phase);
}

void MotionWorld::step_physics_beside_commands(bool full) {
  // The next step's commands are made while Box2D takes this one: the first thread steps the world and
  // then joins the others, which sense and steer from the copy of the bodies made after the last step
  // (sensing never reads the b2World). Robots are taken in chunks, whoever is free; each writes only its
  // own robot's state, so threads cannot change the results.
  const auto phase = Clock::now();
  const int n = robot_count();
  constexpr int kChunk = 32;
  std::atomic<int> next{0};
  double box2d = 0;
  std::vector<double> sensing(static_cast<std::size_t>(threads_), 0.0), steering(sensing);
  auto part = [&](int k) {
    if (k == 0) {
      const auto t = Clock::now();
      physics_->step(config_.time_step);
      box2d = seconds_since(t);
    }
    for (int first; (first = next.fetch_add(kChunk)) < n;) {
      const int last = std::min(n, first + kChunk);
      auto t = Clock::now();
      for (RobotId r = first; r < last; ++r)
        if (robots_[r].mode == Mode::Driving) read(r, full);
      sensing[k] += seconds_since(t);
      t = Clock::now();
      for (RobotId r = first; r < last; ++r)
        if (robots_[r].mode == Mode::Driving) steer(r);
      steering[k] += seconds_since(t);
    }
  };
  if (threads_ > 1)
    pool().run(part);
  else
    part(0);
  census_.box2d += box2d;
  for (int k = 0; k < threads_; ++k) census_.sense += sensing[k], census_.steer += steering[k];
  census_.overlapped += seconds_since(phase);
}

void MotionWorld::record_contacts() {
  const auto phase = Clock::now();
  std::vector<Touch>& touches = physics_->touches();
  for (const Touch& c : touches) {
    const bool a_robot = c.a < kStaticTag, b_robot = c.b < kStaticTag;
    ContactEvent e{time_, kNoRobot, kNoRobot, ObstacleKind::Rubble, c.where};
    if (a_robot && b_robot) {
      ++counts_.robot_robot;
      e.a = static_cast<RobotId>(c.a - 1);
      e.b = static_cast<RobotId>(c.b - 1);
    } else {
      e.a = static_cast<RobotId>((a_robot ? c.a : c.b) - 1);
      e.obstacle = static_cast<ObstacleKind>((a_robot ? c.b : c.a) - kStaticTag);
      ++(e.obstacle == ObstacleKind::Wall ? counts_.robot_wall : counts_.robot_obstacle);
    }
    if (events_.size() < kMaxEvents) events_.push_back(e);
  }
  touches.clear();
  census_.contacts += seconds_since(phase);
}

void MotionWorld::step() {
  const auto began = Clock::now();
  // Sensing in full every motion.sense_every steps; in between, only the neighbours' moves.
  const bool full = steps_ % config_.sense_every == 0;
  if (full) place_robots();
  if (config_.actuation_latency == 0) sense_and_steer(full);
  act();
  if (config_.actuation_latency == 0)
    step_physics();
  else
    step_physics_beside_commands(full);
  stuck_.clear();
  for (RobotId r = 0; r < robot_count(); ++r)
    if (std::exchange(robots_[r].escaped, false)) stuck_.push_back(r);
  copy_bodies();
  time_ += config_.time_step;
  ++steps_;
  record_contacts();
  census_.step += seconds_since(began);
}

}  // namespace hexswarm
