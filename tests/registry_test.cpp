// The registry: components own their options, the scenario reader validates them, and a strategy added
// here (a test fixture, registered nowhere else) runs without a line of sim/ knowing it.
#include "hexswarm/api/registry.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "helpers.hpp"

namespace hexswarm {
namespace {

// Explores where it stands, otherwise walks to the nearest cell it believes unexplored, but only up to
// `reach` cells away, and waits when there is none: the simplest honest strategy, with one option.
class NearestWithin final : public Strategy {
 public:
  explicit NearestWithin(const Options& o) : reach_(static_cast<int>(o.integer("reach"))) {}
  std::string name() const override { return "nearest_within"; }
  void reset(const StrategyContext& context) override {
    paths_ = std::make_unique<PathFinder>(context.map);
    reset_calls_ = static_cast<int>(context.start_cells.size());
  }
  Command decide(const RobotView& v) override {
    if (!v.belief.explored(v.cell) && !v.sensors.cell_taken_by_other(v.self)) return Command::explore(v.cell);
    const CellId target = paths_->nearest(
        v.cell,
        [&](CellId c, int) { return c != v.cell && !v.belief.explored(c) && !v.belief.claimed_by_other(c, v.self); },
        reach_);
    if (target == kNoCell) return Command::wait();
    return Command::move(target, paths_->path(v.cell, target));
  }
  std::map<std::string, std::int64_t> counters() const override { return {{"robots_at_reset", reset_calls_}}; }

 private:
  int reach_;
  std::unique_ptr<PathFinder> paths_;
  int reset_calls_ = 0;
};

Registry with_fixture() {
  Registry r = testing::components();
  OptionSchema options;
  options.integer("reach", 1000, 1, 1000, "cells the search reaches");
  r.add(StrategyInfo{"nearest_within", "a test fixture", options,
                     [](const Options& o) { return std::make_unique<NearestWithin>(o); }});
  return r;
}

const char* kScenario =
    "map: {width: 8, height: 6, explore_time: [1, 3]}\nrobots: {count: 3}\nstrategy: nearest_within\n"
    "nearest_within: {reach: 50}\n";

TEST(Registry, AStrategyRegisteredInATestIsSelectableAndItsOptionsValidated) {
  const Registry r = with_fixture();
  const LoadedScenario loaded = parse_scenario(kScenario, "test.yaml", {}, r);
  const Scenario& s = loaded.scenario;
  EXPECT_EQ(s.strategy, "nearest_within");
  EXPECT_EQ(s.options("nearest_within").integer("reach"), 50);
  const auto strategy = make_strategy(r, s, s.strategy);
  const RunResult res = run_grid(s, *loaded.site, *strategy);
  EXPECT_TRUE(res.completed) << res.status;
  EXPECT_EQ(res.cells_explored, 48);
  EXPECT_EQ(res.strategy, "nearest_within");
  EXPECT_EQ(res.strategy_counters.at("robots_at_reset"), 3);

  auto error = [&](const std::string& yaml) {
    try {
      parse_scenario(yaml, "test.yaml", {}, r);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("map: {width: 8, height: 6}\nrobots: {count: 3}\nnearest_within: {reach: 0}\n"),
            "test.yaml:3:25: error: nearest_within.reach: must be between 1 and 1000, got 0");
  EXPECT_EQ(error("map: {width: 8, height: 6}\nrobots: {count: 3}\nnearest_within: {rech: 5}\n"),
            "test.yaml:3:18: error: nearest_within.rech: unknown key 'rech'; did you mean 'reach'?");
  // The shipped registry knows nothing of it.
  EXPECT_EQ(testing::components().strategy("nearest_within"), nullptr);
  try {
    parse_scenario("map: {width: 8, height: 6}\nrobots: {count: 3}\nstrategy: nearest_within\n", "test.yaml", {},
                   testing::components());
    FAIL() << "the shipped registry accepted a fixture's strategy";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(),
                 "test.yaml:3:11: error: strategy: unknown value 'nearest_within'; expected one of: gebea, "
                 "parallel_alignment, cohesive, frontier");
  }
  EXPECT_EQ(error(kScenario).find("accepted"), 0U);
}

TEST(Registry, AnOverrideOfAComponentOptionIsValidatedToo) {
  const Registry r = with_fixture();
  try {
    parse_scenario(kScenario, "test.yaml", {parse_override("nearest_within.reach=5000")}, r);
    FAIL() << "accepted an out-of-range override";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "--set nearest_within.reach: error: must be between 1 and 1000, got 5000");
  }
}

TEST(Registry, NamesAreUniqueAndSectionsDoNotShadowTheScenariosOwn) {
  Registry r = testing::components();
  EXPECT_THROW(r.add(StrategyInfo{"gebea", "again", {}, [](const Options&) { return std::unique_ptr<Strategy>(); }}),
               std::logic_error);
  OptionSchema o;
  o.integer("x", 1, 0, 2, "x");
  r.add(StrategyInfo{"map", "a strategy whose section would be the map's", o,
                     [](const Options&) { return std::unique_ptr<Strategy>(); }});
  EXPECT_THROW(scenario_schema(r), std::logic_error);
}

TEST(Registry, TheTypedConfigsDefaultsAreTheSchemas) {
  // A scenario that gives nothing optional gets the schema's defaults; the structs' own initialisers
  // (used by code that builds a config by hand) must say the same.
  const Scenario s = testing::scenario_from("map: {width: 5, height: 5}\nrobots: {count: 1}\n");
  const CommConfig comm;
  EXPECT_EQ(s.comm.range, comm.range);
  EXPECT_EQ(s.comm.hop_latency, comm.hop_latency);
  EXPECT_EQ(s.comm.loss, comm.loss);
  EXPECT_EQ(s.comm.hello_timeout, comm.hello_timeout);
  EXPECT_EQ(s.comm.share, comm.share);
  const RenderConfig render;
  EXPECT_EQ(s.render.every, render.every);
  EXPECT_EQ(s.render.width, render.width);
  EXPECT_EQ(s.render.height, render.height);
  EXPECT_EQ(s.render.cell_ids, render.cell_ids);
  const MotionConfig m;
  EXPECT_EQ(s.motion.cell_radius, m.cell_radius);
  EXPECT_EQ(s.motion.robot_radius, m.robot_radius);
  EXPECT_EQ(s.motion.wheel_base, m.wheel_base);
  EXPECT_EQ(s.motion.max_speed, m.max_speed);
  EXPECT_EQ(s.motion.max_accel, m.max_accel);
  EXPECT_EQ(s.motion.time_step, m.time_step);
  EXPECT_EQ(s.motion.seconds_per_step, m.seconds_per_step);
  EXPECT_EQ(s.motion.decisions_per_step, m.decisions_per_step);
  EXPECT_EQ(s.motion.sensor_range, m.sensor_range);
  EXPECT_EQ(s.motion.rays, m.rays);
  EXPECT_EQ(s.motion.sense_every, m.sense_every);
  EXPECT_EQ(s.motion.actuation_latency, m.actuation_latency);
  EXPECT_EQ(s.motion.safety_margin, m.safety_margin);
  EXPECT_EQ(s.motion.rubble_density, m.rubble_density);
  EXPECT_EQ(s.explore_min, Scenario{}.explore_min);
  EXPECT_EQ(s.explore_max, Scenario{}.explore_max);
  EXPECT_EQ(s.seed, Scenario{}.seed);
  // The first registered of each kind is the default.
  EXPECT_EQ(s.strategy, testing::components().strategy_names().front());
  EXPECT_EQ(s.task_allocation, testing::components().allocator_names().front());
  EXPECT_EQ(s.motion.avoidance, testing::components().pilot_names().front());
}

TEST(Registry, ListingNamesEveryComponentWithItsKind) {
  const std::string listing = with_fixture().listing();
  EXPECT_NE(listing.find("strategy  nearest_within      a test fixture\n"), std::string::npos) << listing;
  EXPECT_NE(listing.find("allocator roaming"), std::string::npos) << listing;
  EXPECT_NE(listing.find("pilot     none"), std::string::npos) << listing;
}

TEST(Registry, DocsScenarioKeysIsWhatTheProgramPrints) {
  std::ifstream in(std::string(HEXSWARM_SOURCE_DIR) + "/docs/scenario-keys.md", std::ios::binary);
  std::stringstream page;
  page << in.rdbuf();
  EXPECT_EQ(page.str(), keys_markdown(testing::components()))
      << "docs/scenario-keys.md is out of date: ./build/hexswarm keys --markdown > docs/scenario-keys.md";
}

TEST(Registry, KeysOfOneSectionIncludeItsListItems) {
  const std::string tasks = keys_listing(testing::components(), "tasks");
  EXPECT_NE(tasks.find("tasks[].cell"), std::string::npos) << tasks;
  EXPECT_EQ(tasks.find("comm."), std::string::npos) << tasks;
  const std::string gebea = keys_listing(testing::components(), "gebea");
  EXPECT_EQ(gebea.rfind("gebea.consult ", 0), 0U) << gebea;
  EXPECT_THROW(keys_listing(testing::components(), "gebee"), ScenarioError);
}

}  // namespace
}  // namespace hexswarm
