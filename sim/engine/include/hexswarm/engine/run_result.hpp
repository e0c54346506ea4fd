#pragma once
// What a run reports (summary.json is made of it), and how it is asked for (RunOptions), at both levels.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexswarm/api/frame.hpp"
#include "hexswarm/radio/knowledge.hpp"
#include "hexswarm/api/observer.hpp"
#include "hexswarm/api/tasks.hpp"

namespace hexswarm {

struct CoverageSample {
  Tick time;
  double explored_fraction;
  int networks;
  double largest_network_share;
};

// What the motion level adds to a run's result.
struct MotionResult {
  double completion_seconds = 0;
  double seconds_per_step = 0;  // as used: a whole number of physics steps per decision round
  double time_step = 0;
  int decisions_per_step = 0;
  std::uint64_t robot_robot = 0;  // contacts that began
  std::uint64_t robot_obstacle = 0;
  std::uint64_t robot_wall = 0;
  double min_clearance = 0;  // m, the smallest gap any robot's sensors measured
  // Per cell-to-cell transit (from leaving one waypoint, or setting off, to reaching the next): steps.
  std::vector<double> transit_steps;
  // Robot-steps that driving robots fell short of full speed towards their waypoint, by reason.
  std::map<std::string, double> lost_steps;
  double driving_steps = 0;   // robot-steps spent driving
  std::uint64_t escapes = 0;  // detours out of a local minimum (MotionWorld::kStuckSeconds)
  std::uint64_t rooms_made = 0;  // times a standing robot stepped aside for a stuck one
  // Faults `hexswarm validate` reports: contacts and broken invariants, each with robots, where, when.
  std::vector<std::string> faults;
  std::uint64_t fault_count = 0;  // faults_ may be capped; this is not
};

// One task's outcome; times in grid steps (-1: never).
struct TaskOutcome {
  Offset cell;
  int robots = 0;  // how many the task needs
  int duration = 0;
  Tick appears = 0;  // grid step
  Tick found_at = -1;
  Tick solved_at = -1;
  bool unsolvable = false;
  RobotId finder = kNoRobot;
  Tick expired_at = -1;  // grid step a rescue's civilian died, or a fire ended that nobody put out
  TaskKind kind = TaskKind::Listed;
};

struct TaskResult {
  std::string allocator;
  std::vector<TaskOutcome> tasks;
  std::map<std::string, double> period_share;  // share of live robot-ticks in each period
  // Of the robot-ticks spent approaching a live leader, the share in the leader's network.
  double approach_connected_fraction = 1.0;
  MessageCounts messages;  // the allocator's messages (hiring), apart from the beliefs' broadcasts
  std::map<std::string, std::uint64_t> counters;
};

// The buried civilians at the run's end (docs/outputs.md): how many, saved (dug out), dead (out of hit
// points), their hit points summed (the dead count 0) and rcrs-server's score of them.
struct CivilianResult {
  int total = 0;
  int saved = 0;
  int dead = 0;
  double hp_sum = 0;
  double score = 0;
};

// The buildings at the run's end by fire state (rcrs-server's fieryness: burning is heating, burning or
// inferno; extinguished is put out with fuel left; unburnt includes water damage only), and rcrs-server's
// building damage score: their floor area weighted by state, over all of it.
struct BuildingResult {
  int total = 0;
  int unburnt = 0;
  int burning = 0;
  int extinguished = 0;
  int burnt_out = 0;
  int reignited = 0;  // buildings that caught fire again after water had put them out
  double score = 1;
  // At the end of each grid step, from before the first: the buildings burning, and burnt out.
  std::vector<std::pair<int, int>> by_step;
};

// Wall time of each phase of the mission loop, summed over the ticks, and of the whole loop (b2Profile
// is the model). Not part of a run's results: it differs from run to run, and byte-identity checks
// leave it out.
struct RunProfile {
  double failures_s = 0;
  double radio_s = 0;    // who hears whom, hellos, relays, merges, de-listings
  double decide_s = 0;   // task hiring and the strategy's decisions
  double act_s = 0;      // moving (at the motion level: sensing, steering, physics), exploring, task work
  double observe_s = 0;  // the observers: coverage, connectivity, strays, frames
  double total_s = 0;
  RadioCensus radio;  // what the radio rounds handled (see radio_s)
};

struct RunResult {
  std::string scenario;
  std::string strategy;
  std::string strategy_note;  // the registry's description of the strategy, when the caller gives it
  std::string share;          // the comm.share actually used
  std::uint64_t seed = 0;
  Provenance provenance;  // the scenario's
  bool completed = false;
  std::string status;  // "completed" or why the run ended early
  Tick completion_time = 0;
  // The steps a run may take (max_ticks, or its default): a run that did not complete had not by then.
  Tick step_limit = 0;
  int cells_total = 0;
  int cells_explored = 0;
  Tick lower_bound = 0;
  double connected_fraction = 0;
  double largest_network_share = 0;
  int overlap_cells = 0;
  std::uint64_t messages = 0;
  std::uint64_t delistings = 0;
  std::uint64_t false_delistings = 0;
  int robots_failed = 0;
  int explorations_interrupted = 0;  // cells whose exploration a failure cut short: they are explored again
  // Per failure: grid steps until the failed robot's former radio neighbours that still live are in one
  // network again (0 when fewer than two remain); failures whose neighbours never met again count apart.
  std::vector<Tick> reconnect_times;
  int never_reconnected = 0;
  // Strays: robots outside the largest network at tick 0. A stray has joined once it is in the largest
  // network of some tick; join times are grid steps from the start.
  int strays = 0;
  int strays_joined = 0;
  std::vector<Tick> stray_join_times;
  int max_belief_objects = 0;
  std::uint64_t network_splits = 0;
  std::map<std::string, std::int64_t> strategy_counters;
  std::vector<CoverageSample> coverage;  // one sample per tick, tick 0 before anything happened
  int ticks_per_step = 1;                // coverage times are ticks; a grid step is this many
  std::optional<MotionResult> motion;    // at the motion level
  std::optional<TaskResult> tasks;       // when the scenario has tasks
  std::optional<CivilianResult> civilians;  // when the scenario's civilians are enabled
  std::optional<BuildingResult> buildings;  // when its fire is enabled
  RunProfile profile;
};

// Thrown out of a run whose RunOptions::stop was set (a signal, say): the run has no result.
class RunStopped : public std::runtime_error {
 public:
  RunStopped() : std::runtime_error("the run was stopped") {}
};

struct RunOptions {
  KnowledgeModel knowledge = KnowledgeModel::Automatic;
  // When set, the knowledge is checked against this model in lockstep (make_checked_knowledge): a
  // differential test's oracle. The run's results are the knowledge model's.
  std::optional<KnowledgeModel> oracle;
  // When set, receives a Frame at tick 0, every scenario.render.every ticks, and at the end.
  FrameSink* frames = nullptr;
  // When set, receives a Frame carrying the knowledge at tick 0, after every tick (every render.every
  // seconds at the motion level), and at the end: what a trace writes.
  FrameSink* trace = nullptr;
  // The trace's frames come every this many of those (a large run's trace is otherwise gigabytes).
  int trace_every = 1;
  // When set, called after every tick with the tick and the explored fraction (for progress lines).
  std::function<void(Tick, double)> progress;
  // Motion level: threads for sensing and steering (results do not depend on it).
  int threads = 1;
  // Who hires robots for tasks; required when the scenario has tasks.
  TaskAllocator* allocator = nullptr;
  // More observers of the loop, told after the run's own.
  std::vector<MissionObserver*> observers;
  // When set and true at the start of a tick, the run throws RunStopped.
  const std::atomic<bool>* stop = nullptr;
};

}  // namespace hexswarm
