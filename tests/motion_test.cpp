// The motion level: kinematics, the Box2D world and its reactive pilot, and whole motion-level runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "helpers.hpp"
#include "hexswarm/behaviors/reactive_pilot.hpp"
#include "hexswarm/robots/diff_drive.hpp"
#include "hexswarm/engine/motion_run.hpp"
#include "hexswarm/engine/motion_world.hpp"
#include "hexswarm/io/report.hpp"

namespace hexswarm {
namespace {

using Eigen::Vector2d;
using testing::scenario_from;
using testing::shipped;

constexpr double kPi = std::numbers::pi;

TEST(DiffDrive, WheelSpeedsAndTwistConvertBothWays) {
  const DiffDrive d(DriveLimits{0.25, 0.5, 1.0});
  const WheelSpeeds w = d.to_wheels(Twist(0.3, 1.0));
  EXPECT_NEAR(w.x(), 0.175, 1e-12);  // left = v - w b / 2
  EXPECT_NEAR(w.y(), 0.425, 1e-12);
  const Twist back = d.to_twist(w);
  EXPECT_NEAR(back.x(), 0.3, 1e-12);
  EXPECT_NEAR(back.y(), 1.0, 1e-12);
}

TEST(DiffDrive, LimitsBoundWheelAccelerationAndKeepTheCurvature) {
  const DiffDrive d(DriveLimits{0.25, 0.5, 1.0});
  // From rest, one 0.05 s step at 1 m/s^2 reaches 0.05 m/s.
  EXPECT_NEAR(d.limit(Twist(0, 0), Twist(1.0, 0), 0.05).x(), 0.05, 1e-12);
  // Asking for more than the wheels can do scales both wheels: the curvature w / v stays 4 / 1.
  const Twist wanted(1.0, 4.0);
  Twist t(0, 0);
  for (int i = 0; i < 100; ++i) t = d.limit(t, wanted, 0.05);
  EXPECT_NEAR(t.y() / t.x(), 4.0, 1e-9);
  EXPECT_NEAR(d.to_wheels(t).cwiseAbs().maxCoeff(), 0.5, 1e-9);
}

TEST(MetricLayout, EveryCentreLiesInItsOwnCellAndEdgesSeparateNeighbours) {
  const MetricLayout layout(1.0);
  const HexMap map(7, 6);
  std::array<CellId, 6> nb{};
  for (CellId c = 0; c < map.cell_count(); ++c) {
    const Offset o = map.offset(c);
    EXPECT_EQ(layout.cell_at(layout.centre(o)), o);
    const int k = map.neighbours(c, nb);
    for (int i = 0; i < k; ++i) {
      // The edge midpoint lies sqrt(3)/2 of the way out: just inside is this cell, just outside the neighbour.
      const Vector2d towards = layout.centre(map.offset(nb[i])) - layout.centre(o);
      EXPECT_EQ(layout.cell_at(layout.centre(o) + towards * 0.45), o);
      EXPECT_EQ(layout.cell_at(layout.centre(o) + towards * 0.55), map.offset(nb[i]));
    }
  }
}

struct World {
  MotionConfig config;
  ReactivePilot pilot{pilot_params(MotionConfig{})};
  std::unique_ptr<MotionWorld> world;
  explicit World(const std::vector<Obstacle>& obstacles = {}, const Pilot* use = nullptr, MotionConfig c = {})
      : config(c), world(std::make_unique<MotionWorld>(config, obstacles, use ? *use : pilot, 1)) {}
  // Steps until every robot is within `tolerance` of its goal and at rest, or `seconds` have passed.
  bool run_until_all_at(const std::vector<Vector2d>& goals, double seconds, double tolerance = 0.1) {
    while (world->time() < seconds) {
      world->step();
      bool all = true;
      for (RobotId r = 0; r < world->robot_count(); ++r)
        all = all && (world->pose(r).position - goals[r]).norm() < tolerance && std::abs(world->twist(r).x()) < 0.05;
      if (all) return true;
    }
    return false;
  }
};

// Six robots on a circle of 1.5 m, each sent to the point opposite: they all meet in the middle.
std::vector<Vector2d> six_across_a_circle(World& w) {
  std::vector<Vector2d> goals;
  for (int i = 0; i < 6; ++i) {
    const double a = kPi / 3 * i;
    w.world->add_robot(1.5 * Vector2d(std::cos(a), std::sin(a)), a + kPi);
    goals.push_back(-1.5 * Vector2d(std::cos(a), std::sin(a)));
  }
  for (RobotId r = 0; r < 6; ++r) w.world->drive(r, goals[r], true);
  return goals;
}

TEST(MotionWorld, ARobotReachesAWaypointAndStopsThere) {
  World w;
  w.world->add_robot({0, 0}, 0);
  w.world->drive(0, {3, 0}, true);
  ASSERT_TRUE(w.run_until_all_at({{3, 0}}, 20, 0.05));
  // 3 m at 0.5 m/s is 6 s; speeding up and braking at 1 m/s^2 add about 0.5 s.
  EXPECT_GT(w.world->time(), 6.0);
  EXPECT_LT(w.world->time(), 7.5);
  EXPECT_EQ(w.world->contacts().total(), 0u);
}

TEST(MotionWorld, ARobotGoesRoundAnObstacleWithoutTouchingIt) {
  const Obstacle block{ObstacleKind::Rubble, {{1.3, -0.25}, {1.7, -0.25}, {1.7, 0.25}, {1.3, 0.25}}};
  World w({block});
  w.world->add_robot({0, 0}, 0);
  w.world->drive(0, {3, 0}, true);
  ASSERT_TRUE(w.run_until_all_at({{3, 0}}, 30));
  EXPECT_EQ(w.world->contacts().total(), 0u);
  EXPECT_GT(w.world->min_clearance(), 0.0);
}

TEST(MotionWorld, TwoRobotsMeetingHeadOnPassWithoutTouching) {
  World w;
  w.world->add_robot({0, 0}, 0);
  w.world->add_robot({4, 0}, kPi);
  w.world->drive(0, {4, 0}, true);
  w.world->drive(1, {0, 0}, true);
  ASSERT_TRUE(w.run_until_all_at({{4, 0}, {0, 0}}, 40));
  EXPECT_EQ(w.world->contacts().total(), 0u);
  EXPECT_GT(w.world->min_clearance(), 0.0);
}

TEST(MotionWorld, SixRobotsSwappingPlacesAcrossACircleNeverTouch) {
  World w;
  const std::vector<Vector2d> goals = six_across_a_circle(w);
  ASSERT_TRUE(w.run_until_all_at(goals, 120));
  EXPECT_EQ(w.world->contacts().total(), 0u);
}

TEST(MotionWorld, ActingAStepLateStillStopsOnTheWaypointAndPassesWithoutTouching) {
  // motion.actuation_latency 1: every command acts a step after its reading, steered from the pose the
  // command acting now leads to. Without that prediction the robot would overshoot and circle.
  MotionConfig late;
  late.actuation_latency = 1;
  World one({}, nullptr, late);
  one.world->add_robot({0, 0}, 0);
  one.world->drive(0, {3, 0}, true);
  ASSERT_TRUE(one.run_until_all_at({{3, 0}}, 20, 0.05));
  EXPECT_GT(one.world->time(), 6.0);
  EXPECT_LT(one.world->time(), 7.5);
  World six({}, nullptr, late);
  const std::vector<Vector2d> goals = six_across_a_circle(six);
  ASSERT_TRUE(six.run_until_all_at(goals, 120));
  EXPECT_EQ(six.world->contacts().total(), 0u);
  EXPECT_GT(six.world->min_clearance(), 0.0);
}

TEST(MotionWorld, ThousandsOfRobotsMoveAlikeOnOneAndTwoThreads) {
  // From 1,024 robots applying the commands and copying the bodies are split over the threads too;
  // with latency 1, sensing and steering run beside Box2D's step. Neither may change a trajectory.
  for (const int latency : {0, 1}) {
    MotionConfig c;
    c.actuation_latency = latency;
    std::vector<Vector2d> poses[2];
    for (const int threads : {1, 2}) {
      World w({}, nullptr, c);
      w.world->set_threads(threads);
      for (int r = 0; r < 1100; ++r) {  // a 1 m lattice, each driving to the point 2 m east and 1 m north
        const Vector2d at(1.0 * (r % 40), 1.0 * (r / 40));
        w.world->add_robot(at, 0.1 * (r % 7));
        w.world->drive(r, at + Vector2d(2, 1), true);
      }
      for (int step = 0; step < 60; ++step) w.world->step();
      for (RobotId r = 0; r < w.world->robot_count(); ++r) poses[threads - 1].push_back(w.world->pose(r).position);
      EXPECT_EQ(w.world->contacts().total(), 0u) << "latency " << latency << ", " << threads << " threads";
    }
    EXPECT_EQ(poses[0], poses[1]) << "latency " << latency;
  }
}

TEST(MotionWorld, WithoutAvoidanceTheContactIsCountedAndNamed) {
  const StraightPilot straight(pilot_params(MotionConfig{}));
  World w({}, &straight);
  w.world->add_robot({0, 0}, 0);
  w.world->add_robot({4, 0}, kPi);
  w.world->drive(0, {4, 0}, true);
  w.world->drive(1, {0, 0}, true);
  w.run_until_all_at({{4, 0}, {0, 0}}, 10);
  EXPECT_GE(w.world->contacts().robot_robot, 1u);
  ASSERT_FALSE(w.world->contact_events().empty());
  const ContactEvent& e = w.world->contact_events().front();
  EXPECT_EQ(std::min(e.a, e.b), 0);
  EXPECT_EQ(std::max(e.a, e.b), 1);
  EXPECT_NEAR(e.where.x(), 2.0, 0.1);  // they meet half way
  // Touching bodies have no clearance left: centres at most two radii apart (and a robot radius of
  // clearance would mean the other body's radius was left out).
  EXPECT_LT(w.world->min_clearance(), 0.01);
}

TEST(MotionWorld, RubbleStaysInsideItsCellAndClearOfTheLanesBetweenCentres) {
  const Scenario s = scenario_from("map: {width: 8, height: 8}\nrobots: {count: 2}\nmotion: {rubble_density: 1.0}\n");
  const HexMap map = build_map(s);
  const MetricLayout layout(s.motion.cell_radius);
  int pieces = 0;
  std::array<CellId, 6> nb{};
  for (const Obstacle& o : static_obstacles(s, map)) {
    if (o.kind != ObstacleKind::Rubble) continue;
    ++pieces;
    const Offset cell = layout.cell_at(o.corners.front());
    for (const Vector2d& p : o.corners) EXPECT_EQ(layout.cell_at(p), cell);
    const Vector2d c = layout.centre(cell);
    const int k = map.neighbours(map.id(cell), nb);
    for (int i = 0; i < k; ++i) {
      const Vector2d lane = layout.centre(map.offset(nb[i])) - c;
      for (const Vector2d& p : o.corners) {
        const double along = std::clamp((p - c).dot(lane) / lane.squaredNorm(), 0.0, 1.0);
        EXPECT_GE((p - (c + along * lane)).norm(), s.motion.robot_radius + s.motion.safety_margin);
      }
    }
  }
  EXPECT_EQ(pieces, 64);
}

TEST(MotionLevel, ShippedScenariosRunToCompletionWithoutAContact) {
  for (const char* name :
       {"paper_fig4.yaml", "blocked.yaml", "corner.yaml", "lossy_radio.yaml", "strays.yaml", "failures.yaml",
        "motion_demo.yaml", "dense.yaml", "earthquake.yaml", "aftershock.yaml", "large.yaml"}) {
    const Scenario s = shipped(name);
    const RunResult r = testing::run_motion(s, s.strategy);
    ASSERT_TRUE(r.motion.has_value());
    EXPECT_TRUE(r.completed) << name << ": " << r.status;
    EXPECT_EQ(r.motion->fault_count, 0u) << name << ": " << (r.motion->faults.empty() ? "" : r.motion->faults.front());
    EXPECT_GT(r.motion->min_clearance, 0.0) << name;
    EXPECT_EQ(r.cells_explored, r.cells_total) << name;
  }
}

// Poses of every robot at every frame, folded into one number.
class PoseHash final : public FrameSink {
 public:
  void frame(const Frame& f) override {
    for (const RobotMark& m : f.robots)
      for (const float v : {m.x, m.y, m.heading}) {
        std::uint32_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        hash = (hash ^ bits) * 0x100000001b3ULL;
      }
  }
  std::uint64_t hash = 0xcbf29ce484222325ULL;
};

TEST(MotionLevel, TheSameSeedGivesTheSameTrajectories) {
  Scenario s = shipped("motion_demo.yaml");
  s.render.every = 1;
  auto trajectory = [&](std::uint64_t seed, int threads) {
    s.seed = seed;
    PoseHash h;
    RunOptions o;
    o.frames = &h;
    o.threads = threads;
    const RunResult r = testing::run_motion(s, "gebea", o);
    return std::tuple{h.hash, testing::results_json(r), coverage_csv(r)};
  };
  // Too few robots to split sensing and steering, but the threads' count must not reach the outputs.
  const auto a = trajectory(1, 1), b = trajectory(1, 2), c = trajectory(2, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(std::get<0>(a), std::get<0>(c));
}

// From 128 robots sensing and steering are split between threads (and copying and acting from 1,024),
// and with actuation latency 1 they run beside the engine's step: the trajectories must not notice
// either, under either engine.
TEST(MotionLevel, ALargeTeamGivesTheSameTrajectoriesOnAnyNumberOfThreads) {
  for (const char* engine : {"box2d_v2", "box2d_v3"})
  for (const char* latency : {"0", "1"}) {
    Scenario s = shipped("paper_fig4.yaml", {{"robots.count", "200"},
                                             {"map.width", "30"},
                                             {"map.height", "30"},
                                             {"max_ticks", "12"},
                                             {"motion.actuation_latency", latency},
                                             {"motion.engine", engine}});
    s.render.every = 1;
    auto trajectory = [&](int threads) {
      PoseHash h;
      RunOptions o;
      o.frames = &h;
      o.threads = threads;
      const RunResult r = testing::run_motion(s, "gebea", o);
      return std::tuple{h.hash, testing::results_json(r)};
    };
    const auto one = trajectory(1);
    EXPECT_EQ(trajectory(2), one) << engine << ", latency " << latency;
    EXPECT_EQ(trajectory(3), one) << engine << ", latency " << latency;
  }
}

// Box2D v3 under the bodies (motion.engine): the demo completes without a contact, along trajectories
// of its own (another engine integrates and resolves otherwise).
TEST(MotionLevel, Box2dV3DrivesTheDemoWithoutAContact) {
  const Scenario v2 = shipped("motion_demo.yaml");
  const Scenario v3 = shipped("motion_demo.yaml", {{"motion.engine", "box2d_v3"}});
  const RunResult a = testing::run_motion(v2, v2.strategy), b = testing::run_motion(v3, v3.strategy);
  ASSERT_TRUE(b.motion.has_value());
  EXPECT_TRUE(b.completed) << b.status;
  EXPECT_EQ(b.motion->fault_count, 0u) << (b.motion->faults.empty() ? "" : b.motion->faults.front());
  EXPECT_GT(b.motion->min_clearance, 0.0);
  EXPECT_NE(a.motion->completion_seconds, b.motion->completion_seconds);
}

TEST(MotionLevel, SeesTheGridLevelsMapAndBoundAndTimesItsMoves) {
  const Scenario s = shipped("paper_fig4.yaml");
  const RunResult grid = testing::run(s, "parallel_alignment");
  const RunResult motion = testing::run_motion(s, "parallel_alignment");
  EXPECT_EQ(motion.lower_bound, grid.lower_bound);
  EXPECT_EQ(motion.cells_total, grid.cells_total);
  // Parallel alignment makes the same moves at both levels: 10 robots, 2 lanes of 19 moves east and one
  // shift of 10 rows south between them.
  ASSERT_TRUE(motion.motion.has_value());
  EXPECT_EQ(motion.motion->transit_steps.size(), 10u * (2 * 19 + 10));
  const Stat transit = describe(motion.motion->transit_steps);
  EXPECT_GT(transit.mean, 1.0);  // a move costs more than the grid's one step: turning, speeding up, braking
  EXPECT_LT(transit.mean, 1.5);
  // The grid level's time plus what the moves cost beyond one step each, within the decision rounding.
  EXPECT_GT(completion_steps(motion), grid.completion_time);
  EXPECT_LT(completion_steps(motion), grid.completion_time * 1.05);
}

TEST(MotionLevel, BadMotionKeysAreRejectedByName) {
  try {
    scenario_from("map: {width: 4, height: 4}\nrobots: {count: 2}\nmotion: {robot_radius: 0.4}\n");
    FAIL() << "accepted a robot wider than half a cell";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:3:24: error: motion.robot_radius: must be at most a quarter"),
              std::string::npos)
        << e.what();
  }
  // Combinations no crowd could be driven in without contact or stranding are refused with the reason
  // (docs/crowds.md), naming the key.
  for (const auto& [motion, message] : std::vector<std::pair<std::string, std::string>>{
           {"{robot_radius: 0.25, safety_margin: 0.2}",
            "test.yaml:3:45: error: motion.safety_margin: robot_radius + safety_margin is 0.45 m, more than 0.35"},
           {"{robot_radius: 0.25, safety_margin: 0.08, rubble_density: 0.1}",
            "test.yaml:3:67: error: motion.rubble_density: rubble needs robot_radius + safety_margin (0.33 m)"},
           {"{max_speed: 1.0}", "test.yaml:3:21: error: motion.max_speed: a robot at 1 m/s needs 0.55 m to stop"},
           {"{max_accel: 0.1}", "test.yaml:3:9: error: motion.max_speed: a robot at 0.5 m/s needs 1.27 m to stop"},
           // 0.85 m/s is accepted without the latency (0.40 m to stop)
           {"{max_speed: 0.85, actuation_latency: 1}",
            "test.yaml:3:21: error: motion.max_speed: a robot at 0.85 m/s needs 0.446 m to stop (reacting within "
            "sense_every + actuation_latency"}}) {
    try {
      scenario_from("map: {width: 4, height: 4}\nrobots: {count: 2}\nmotion: " + motion + "\n");
      FAIL() << "accepted " << motion;
    } catch (const ScenarioError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  // At the bounds, accepted.
  EXPECT_NO_THROW(scenario_from(
      "map: {width: 4, height: 4}\nrobots: {count: 2}\nmotion: {robot_radius: 0.25, safety_margin: 0.07, "
      "rubble_density: 0.6, max_speed: 0.7}\n"));
  EXPECT_NO_THROW(scenario_from("map: {width: 4, height: 4}\nrobots: {count: 2}\nmotion: {max_speed: 0.85}\n"));
  try {
    scenario_from("map: {width: 4, height: 4}\nrobots: {count: 2}\nmotion: {avoidence: none}\n");
    FAIL() << "accepted an unknown key";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'avoidance'?"), std::string::npos) << e.what();
  }
}

// What a frame says of its time: the steps done and the simulated seconds.
class FrameTimes final : public FrameSink {
 public:
  std::vector<std::pair<Tick, double>> times;
  void frame(const Frame& f) override { times.emplace_back(f.time, f.seconds); }
};

TEST(MotionLevel, AFramesStepIsTheStepsDoneNotTheNextOne) {
  // Frames every 10 s fall between steps of 3.46 s: a frame's step (frames.csv's, the trace's) is the
  // steps completed by then.
  const Scenario s = scenario_from("map: {width: 8, height: 6}\nrobots: {count: 4}\nrender: {every: 10}\n");
  FrameTimes sink;
  RunOptions options;
  options.frames = &sink;
  const RunResult r = testing::run_motion(s, "gebea", options);
  const double step = r.motion->seconds_per_step;
  int between = 0;
  for (const auto& [time, seconds] : sink.times) {
    EXPECT_EQ(time, static_cast<Tick>(std::floor(seconds / step + 1e-9))) << seconds << " s";
    between += std::abs(seconds / step - std::round(seconds / step)) > 0.01;
  }
  EXPECT_GT(between, 3) << "no frame between steps: the test would not tell";
}

}  // namespace
}  // namespace hexswarm
