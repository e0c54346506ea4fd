#pragma once
// Buried civilians whose health runs out (private to sim/): rcrs-server's misc simulator on the hex map,
// as docs/rcrs.md describes it. Each civilian is a rescue task of the task board's: found by exploring its
// cell, solved when its crew has dug for its buriedness; its deadline is its hit points, which its
// injury's growing damage takes away every grid step until it dies (which closes the task) or is saved.
#include <vector>

#include "hexswarm/api/scenario.hpp"
#include "hexswarm/api/tasks.hpp"
#include "hexswarm/core/rng.hpp"
#include "hexswarm/engine/run_result.hpp"

namespace hexswarm {

class Civilians {
 public:
  // Places the scenario's civilians (stream "civilians": cells, buriedness and injuries) on passable
  // cells that hold no task yet, and appends their rescue tasks to `tasks`.
  Civilians(const Scenario& sc, const HexMap& map, std::vector<Task>& tasks);

  // The end of a grid step: every civilian neither saved nor dead takes its damage's growth (rcrs-server's
  // DamageType.progress: d + k d^2 + l + noise, the noise from stream "civilian_damage") off its hit
  // points, rounded as rcrs-server rounds it; one left with none dies at tick `now`.
  void step(Tick now, std::vector<Task>& tasks);

  // What a robot finding the civilian of `task` at tick `now` judges from its hit points and damage: the
  // tick it will die if its damage stopped growing (now + HP / damage grid steps, of `ticks_per_step`
  // ticks); -1 when it has no damage, or `task` is no rescue.
  Tick judged_deadline(int task, Tick now, int ticks_per_step) const;

  // The hit points of the civilian of `task` as a share of the score's 10,000 most, for frames; -1 when
  // `task` is no rescue.
  float health(int task) const;

  CivilianResult result(const std::vector<Task>& tasks) const;

  // rcrs-server's RSL21ScoreFunction: the civilians alive times exp(-5 (1 - H / H_max)), H their summed
  // hit points and H_max 10,000 a civilian, whatever hit points they started with.
  static double score(int alive, double hp_sum, int total);

 private:
  struct Civilian {
    int task;  // its rescue in the board's tasks
    int hp;
    double damage;
  };
  const Civilian* of_task(int task) const;

  CivilianConfig config_;
  std::vector<Civilian> civilians_;
  RandomStream noise_;
};

}  // namespace hexswarm
