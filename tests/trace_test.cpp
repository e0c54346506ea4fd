// The run's trace (docs/trace.md): its frames replayed from their changes give the world and every
// traced robot's belief as the run had them, tick for tick.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "helpers.hpp"
#include "hexswarm/engine/motion_run.hpp"
#include "hexswarm/io/trace.hpp"

namespace fs = std::filesystem;

namespace hexswarm {
namespace {

using nlohmann::json;
using testing::hexswarm_cli;
using testing::scratch;

// Copies a robot's believed-explored cells at one tick, as the C++ side holds them.
class BeliefAt final : public MissionObserver {
 public:
  BeliefAt(Tick tick, RobotId robot) : tick_(tick), robot_(robot) {}
  void after_tick(Tick t, const WorldState& w) override {
    if (t + 1 != tick_) return;
    for (CellId c = 0; c < w.map.cell_count(); ++c)
      if (w.knowledge.view(robot_).explored(c)) explored.insert(c);
    explored_cells = w.explored_cells;
    for (const RobotState& r : w.robots) cells.push_back(r.cell);
  }
  std::set<CellId> explored;
  std::vector<CellId> cells;  // each robot's
  int explored_cells = -1;

 private:
  Tick tick_;
  RobotId robot_;
};

std::vector<json> trace_of(const Scenario& s, const std::string& strategy, std::vector<MissionObserver*> observers,
                           RunResult& result, std::vector<RobotId> beliefs, int every = 1) {
  const fs::path path = scratch("trace.jsonl.gz");
  {
    TraceWriter writer(path.string(), TraceInfo{s.name, strategy, "grid", s.seed, std::move(beliefs), every, s.provenance});
    RunOptions options;
    options.trace = &writer;
    options.trace_every = every;
    options.observers = std::move(observers);
    result = testing::run(s, strategy, options);
    writer.close();
  }
  std::vector<json> lines;
  for (const std::string& line : read_trace_lines(path.string())) lines.push_back(json::parse(line));
  return lines;
}

// The world and one robot's belief as a reader replaying a trace's frames has them.
struct Replay {
  std::vector<int> cells = std::vector<int>(400, 0);
  std::vector<json> robots = std::vector<json>(10);
  std::set<CellId> believed;
  void apply(const json& f, RobotId robot) {
    for (const auto& change : f["cells"]) cells[change[0].get<int>()] = change[1].get<int>();
    for (const auto& m : f["robots"]) robots[m[0].get<int>()] = m;
    if (f.contains("beliefs") && f["beliefs"].contains(std::to_string(robot)))
      for (const auto& c : f["beliefs"][std::to_string(robot)].value("explored", json::array()))
        believed.insert(c.get<CellId>());
  }
};

TEST(Trace, ReplayedFramesGiveTheRunsCoverageAndEveryBelief) {
  const Scenario s = testing::shipped("paper_fig4.yaml");
  constexpr Tick kAt = 300;
  constexpr RobotId kRobot = 4;
  BeliefAt snapshot(kAt, kRobot);
  RunResult r;
  const std::vector<json> lines = trace_of(s, "gebea", {&snapshot}, r, {0, kRobot});
  ASSERT_TRUE(r.completed);
  const json& header = lines.front();
  EXPECT_EQ(header["format"], "hexswarm-trace");
  EXPECT_EQ(header["width"], 20);
  EXPECT_EQ(header["robots"], 10);
  EXPECT_EQ(header["beliefs"], json::array({0, kRobot}));
  // A frame at tick 0 and after every tick: completion_time + 1 frames, their times 0, 1, 2, ...
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(r.completion_time) + 2);
  Replay replay;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const json& f = lines[i];
    ASSERT_EQ(f["t"], static_cast<int>(i - 1));
    if (i == 1) {
      ASSERT_EQ(f["robots"].size(), 10U);  // the first frame has every robot
    }
    replay.apply(f, kRobot);
    // Cells explored or being explored again (states 2 and 4) are those coverage.csv counts.
    const auto& state = replay.cells;
    const int explored = static_cast<int>(std::count(state.begin(), state.end(), 2) +
                                          std::count(state.begin(), state.end(), 4));
    EXPECT_NEAR(f["explored"].get<double>(), r.coverage[i - 1].explored_fraction, 1e-12) << i;
    if (f["t"] != kAt) continue;
    EXPECT_EQ(explored, snapshot.explored_cells);
    // The robot's belief, replayed from the trace, is the one the C++ side held at that tick.
    EXPECT_EQ(replay.believed, snapshot.explored);
    EXPECT_LT(replay.believed.size(), 400U);  // mid-run: the test would be void on a finished map
    EXPECT_GT(replay.believed.size(), 0U);
    for (RobotId k = 0; k < 10; ++k) EXPECT_EQ(replay.robots[k][1].get<CellId>(), snapshot.cells[k]) << k;
  }
  // At the end every cell is explored (a robot may still stand exploring one again).
  const auto& state = replay.cells;
  EXPECT_EQ(std::count(state.begin(), state.end(), 2) + std::count(state.begin(), state.end(), 4), 400);
}

TEST(Trace, EveryKthStepReplaysToTheStatesOfTheWholeTrace) {
  const Scenario s = testing::shipped("paper_fig4.yaml");
  constexpr int kEvery = 7;
  constexpr RobotId kRobot = 3;
  RunResult whole_run, sparse_run;
  const std::vector<json> whole = trace_of(s, "gebea", {}, whole_run, {kRobot});
  const std::vector<json> sparse = trace_of(s, "gebea", {}, sparse_run, {kRobot}, kEvery);
  EXPECT_EQ(sparse.front()["every"], kEvery);
  // Frames at 0, 7, 14, ... and at the end.
  const int steps = whole_run.completion_time;
  ASSERT_EQ(sparse.size(), static_cast<std::size_t>(steps / kEvery + 1 + (steps % kEvery != 0) + 1));
  Replay a, b;
  std::size_t j = 1;
  for (std::size_t i = 1; i < sparse.size(); ++i) {
    b.apply(sparse[i], kRobot);
    const int t = sparse[i]["t"].get<int>();
    EXPECT_TRUE(t % kEvery == 0 || t == steps) << t;
    while (whole[j]["t"].get<int>() < t) a.apply(whole[j++], kRobot);
    a.apply(whole[j++], kRobot);
    EXPECT_EQ(a.cells, b.cells) << t;
    EXPECT_EQ(a.robots, b.robots) << t;
    EXPECT_EQ(a.believed, b.believed) << t;
    EXPECT_EQ(whole[j - 1]["links"], sparse[i]["links"]) << t;
  }
  EXPECT_EQ(j, whole.size());
}

TEST(Trace, RobotsTheTraceDoesNotFollowHaveNoBeliefs) {
  const Scenario s = testing::shipped("paper_fig4.yaml");
  RunResult r;
  const std::vector<json> lines = trace_of(s, "frontier", {}, r, {});
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_FALSE(lines[i].contains("beliefs"));
}

TEST(Trace, CommandLineWritesTheTraceAndRefusesAnUnknownRobot) {
  const fs::path out = scratch("trace-run");
  const std::string paper = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/paper_fig4.yaml";
  const auto ok = hexswarm_cli("run " + paper + " --trace --trace-beliefs 1,3 --out " + out.string());
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto lines = read_trace_lines((out / "trace.jsonl.gz").string());
  EXPECT_EQ(json::parse(lines.front())["beliefs"], json::array({1, 3}));
  EXPECT_FALSE(fs::exists(out / ".trace.tmp"));
  const fs::path bad = scratch("trace-bad");
  const auto refused = hexswarm_cli("run " + paper + " --trace --trace-beliefs 10 --out " + bad.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("--trace-beliefs: error: robot 10 is not in the team (ids 0..9)"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(bad));
}

TEST(Trace, ABuriedCiviliansHitPointsFallUntilItIsSavedOrDead) {
  // The earthquake map's twelve tasks and ten civilians: the civilians' entries carry their hit points.
  const Scenario s = testing::shipped(
      "earthquake.yaml", {{"civilians.enabled", "true"}, {"civilians.count", "10"}, {"civilians.needs", "{medic: 1}"}});
  RunResult r;
  const std::vector<json> lines = trace_of(s, "gebea", {}, r, {});
  std::vector<int> last(22, 10000);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const json& tasks = lines[i]["tasks"];
    ASSERT_EQ(tasks.size(), 22U);
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      ASSERT_EQ(tasks[k].size(), k < 12 ? 4U : 5U) << "only a rescue carries hit points";
      if (k < 12) continue;
      const int hp = tasks[k][4].get<int>();
      EXPECT_LE(hp, last[k]);
      EXPECT_EQ(hp == 0, tasks[k][1].get<int>() == 3) << "dead exactly when drawn as no longer solvable";
      last[k] = hp;
    }
  }
  // At the end, the hit points left are the summary's.
  double sum = 0;
  for (std::size_t k = 12; k < 22; ++k) sum += last[k];
  EXPECT_EQ(sum, r.civilians->hp_sum);
}

TEST(Trace, AtTheMotionLevelFramesCarryPoses) {
  const fs::path out = scratch("trace-motion");
  const std::string demo = std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/paper_fig4.yaml";
  const auto ok = hexswarm_cli("run " + demo + " --level motion --trace --out " + out.string());
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto lines = read_trace_lines((out / "trace.jsonl.gz").string());
  const json header = json::parse(lines.front());
  EXPECT_EQ(header["level"], "motion");
  EXPECT_TRUE(header.contains("robot_radius"));
  const json frame = json::parse(lines[2]);
  ASSERT_TRUE(frame.contains("seconds"));
  EXPECT_EQ(frame["robots"][0].size(), 9U);  // id, cell, activity, period, failed, target, x, y, heading
}

TEST(Trace, EveryBeliefIsTracedUpToSixtyFourRobotsAndNoneBeyond) {
  // As --trace-beliefs's help promises: all, up to 64 robots; none beyond.
  EXPECT_EQ(default_traced_beliefs(64).size(), 64U);
  EXPECT_EQ(default_traced_beliefs(64).back(), 63);
  EXPECT_TRUE(default_traced_beliefs(65).empty());
}

}  // namespace
}  // namespace hexswarm
