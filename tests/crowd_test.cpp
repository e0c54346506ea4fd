// The motion level in crowds (docs/crowds.md): the largest bodies the reader accepts, half a robot per
// cell, rubble; no contact, no stranded robot, whatever the strategy.
#include <gtest/gtest.h>

#include <string>

#include "helpers.hpp"

namespace hexswarm {
namespace {

using testing::scenario_from;

// 18 robots of 0.25 cell radii from a corner of 7 x 6 cells. Before the crowd protocol, a robot whose
// path crossed a cell centre another robot stood on circled it until the tick limit (gebea seeds 1
// and 3, frontier 1 and 2, parallel alignment 1 to 3).
const std::string kSmallCrowd = R"(
name: small-crowd
seed: 1
map: {width: 7, height: 6, explore_time: [1, 6]}
robots: {count: 18, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
motion: {robot_radius: 0.25}
)";

// A wall of blocked cells down the middle of 9 x 7 cells with one gap; 20 robots of the largest size
// start west of it, in rubble, and half the map lies beyond the gap.
const std::string kBottleneck = R"(
name: bottleneck
seed: 1
map:
  width: 9
  height: 7
  explore_time: [1, 6]
  blocked: [[4, 0], [4, 1], [4, 2], [4, 4], [4, 5], [4, 6]]
robots: {count: 20, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
motion: {robot_radius: 0.25, rubble_density: 0.6}
)";

// The crowd of studies/crowd/crowd.yaml, the base of the validation sweep, with some keys set.
Scenario crowd(const std::vector<Override>& overrides) {
  return scenario_from(testing::slurp(std::string(HEXSWARM_SOURCE_DIR) + "/studies/crowd/crowd.yaml"), overrides);
}

std::string first_fault(const RunResult& r) { return r.motion->faults.empty() ? r.status : r.motion->faults.front(); }

void expect_clean(const RunResult& r, const std::string& what) {
  ASSERT_TRUE(r.motion.has_value());
  EXPECT_TRUE(r.completed) << what << ": " << first_fault(r);
  EXPECT_EQ(r.motion->fault_count, 0u) << what << ": " << first_fault(r);
  EXPECT_EQ(r.cells_explored, r.cells_total) << what;
}

TEST(Crowd, NoRobotCirclesACentreAnotherRobotStandsOn) {
  for (const char* strategy : {"gebea", "frontier", "parallel_alignment", "cohesive"})
    for (const int seed : {1, 2, 3}) {
      const Scenario s = scenario_from(kSmallCrowd, {{"seed", std::to_string(seed)}});
      expect_clean(testing::run_motion(s, strategy), std::string(strategy) + " seed " + std::to_string(seed));
    }
}

TEST(Crowd, TheLargestBodiesClearAOneCellBottleneckInRubble) {
  // Cohesive seed 3 (once a robot off its row goes on to where it was bound) stranded two robots bound
  // through the gap: the waiting robots in their way, asked to make room, were stood again at the next
  // decision round (8 a grid step) before they had stepped aside.
  std::uint64_t rooms = 0;
  for (const char* strategy : {"gebea", "frontier", "parallel_alignment", "cohesive"})
    for (const int seed : {1, 2, 3}) {
      const Scenario s = scenario_from(kBottleneck, {{"seed", std::to_string(seed)}});
      const RunResult r = testing::run_motion(s, strategy);
      expect_clean(r, std::string(strategy) + " seed " + std::to_string(seed));
      rooms += r.motion->rooms_made;
    }
  EXPECT_GT(rooms, 0u);  // the robots in the gap's way had to step aside
}

TEST(Crowd, MakingRoomDoesNotDependOnTheThreads) {
  const Scenario s = scenario_from(kBottleneck, {{"seed", "2"}});
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const RunResult a = testing::run_motion(s, "frontier", one), b = testing::run_motion(s, "frontier", two);
  EXPECT_GT(a.motion->rooms_made, 0u);
  EXPECT_EQ(testing::results_json(a), testing::results_json(b));
}

TEST(Crowd, CohesiveFinishesTheBottleneckAtTheGridLevelToo) {
  // Its last lane shares a row with the one before; robots that left for it, and robots sent round the
  // wall whose destination went stale on the way, held their rows unfinished (33 of 57 cells).
  for (const int seed : {1, 2, 3}) {
    const RunResult r = testing::run(scenario_from(kBottleneck, {{"seed", std::to_string(seed)}}), "cohesive");
    EXPECT_TRUE(r.completed) << "seed " << seed << ": " << r.status;
  }
}

TEST(Crowd, CohesiveRowsLeaveALaneWhateverOrderTheirRobotsDecideIn) {
  // At the motion level row mates decide at different moments: the first to leave for the next lane
  // once made those behind find their row unfinished and wait for ever (67 of 168 cells, seed 2).
  for (const int seed : {1, 2, 3}) {
    const Scenario s = crowd({{"seed", std::to_string(seed)},
                              {"robots.count", "17"},
                              {"motion.robot_radius", "0.2"},
                              {"motion.rubble_density", "0.6"}});
    expect_clean(testing::run_motion(s, "cohesive"), "seed " + std::to_string(seed));
  }
}

TEST(Crowd, ARobotPushedOnIntoTheNextCellOfItsPathDrivesForTheOneAfter) {
  // Robot 7 of parallel alignment on the crowd of studies/crowd/crowd.yaml at 0.20 cell radii (seed 2, one step of
  // actuation latency) came into the next cell of its path before passing the waypoint before it. The
  // executor took the next one as its waypoint but never told the body, which circled the skipped one
  // until the tick limit (116 of 168 cells).
  const Scenario s = crowd({{"seed", "2"},
                            {"strategy", "parallel_alignment"},
                            {"motion.robot_radius", "0.2"},
                            {"motion.actuation_latency", "1"}});
  expect_clean(testing::run_motion(s, "parallel_alignment"), "parallel alignment seed 2");
}

TEST(Crowd, TheRobotInTheWayMakesRoomEvenFromItsCellsEdge) {
  // Parallel alignment, 84 robots of the largest bodies in rubble, seed 1. Asking the nearest standing
  // robot, robot 1 circled short of its waypoint, on which robot 76 stood behind a rubble piece, while
  // robot 61, nearer, stepped aside in vain (the tick limit, 166 of 168 cells). Asking robot 76 (the
  // one nearest the way) but stepping only off the way on its own side, robot 10 stranded instead:
  // robot 9, in its way at its cell's edge, could not step further out (102 of 168 cells).
  const Scenario s =
      crowd({{"seed", "1"}, {"robots.count", "84"}, {"motion.robot_radius", "0.25"}, {"motion.rubble_density", "0.6"}});
  const RunResult r = testing::run_motion(s, "parallel_alignment");
  expect_clean(r, "parallel alignment seed 1");
  EXPECT_GT(r.motion->rooms_made, 0u);
}

TEST(Crowd, SteeringAStepAheadOfThePhysicsKeepsCrowdsCleanOnAnyNumberOfThreads) {
  // With motion.actuation_latency 1, sensing and steering for the next step run beside Box2D's step,
  // on the second thread while the first steps the world: the commands act a step after the reading.
  for (const char* strategy : {"gebea", "frontier", "parallel_alignment", "cohesive"})
    for (const int seed : {1, 2}) {
      const Scenario s =
          scenario_from(kSmallCrowd, {{"seed", std::to_string(seed)}, {"motion.actuation_latency", "1"}});
      expect_clean(testing::run_motion(s, strategy), std::string(strategy) + " seed " + std::to_string(seed));
    }
  const Scenario late = scenario_from(kBottleneck, {{"seed", "2"}, {"motion.actuation_latency", "1"}});
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const RunResult a = testing::run_motion(late, "frontier", one), b = testing::run_motion(late, "frontier", two);
  expect_clean(a, "bottleneck, frontier");
  EXPECT_EQ(testing::results_json(a), testing::results_json(b));
  // The latency is there: the same run acting in the step of each reading goes otherwise.
  const RunResult now = testing::run_motion(scenario_from(kBottleneck, {{"seed", "2"}}), "frontier", two);
  EXPECT_NE(testing::results_json(now), testing::results_json(b));
}

}  // namespace
}  // namespace hexswarm
