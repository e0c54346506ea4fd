#pragma once
// Parallel alignment, the paper's baseline (Schlecht, Altenburg et al. 2003), RECONSTRUCTED: the
// original text is not available; this follows the reconstruction in docs/model.md and is labelled as one
// wherever it is reported.
//
// The robots stand in a vertical line (one column, consecutive rows: always neighbours in odd-r). Each
// explores its own cell; the line waits until every member's cell is explored (the slowest sets the
// pace), then every robot moves one column east. At the east edge the line shifts one lane (n rows)
// south and sweeps west: boustrophedon lanes n rows wide. Robots whose row falls below the map in the
// last, narrower lane stay idle. A member whose cell in a column is blocked has nothing to explore
// there and walks round to its next cell. "Every member's cell is explored" is read from the robot's
// own belief, so the lockstep is only as good as what the network carries; a member the robot no longer
// hears (de-listed after comm.hello_timeout ticks) is not waited for, so a line broken by rubble goes on
// as separate pieces rather than waiting forever, and joins up again when its pieces meet. With
// failures: the line goes on without a member it no longer hears, and when the sweep is over each robot
// takes the nearest cell it knows unexplored (what failed members left behind) until none is left.
//
// Expected completion with the line starting at the west edge: close to
// lanes x (width x (E[max of n explore times] + 1) - 1) + (lanes - 1) x n  (see expected_lockstep_time).
#include <memory>
#include <vector>

#include "hexswarm/api/strategy.hpp"
#include "hexswarm/behaviors/cell_choice.hpp"

namespace hexswarm {

class ParallelAlignment final : public Strategy {
 public:
  std::string name() const override { return "parallel_alignment"; }
  void reset(const StrategyContext& context) override;
  Command decide(const RobotView& view) override;

  // The cell robot `member` holds at sweep step `step`, or kNoCell when it has none (spare row, or
  // past the last step).
  CellId slot(int member, int step) const;
  int steps() const { return lanes_ * width_; }

 private:
  bool step_done(const Belief& belief, int step) const;

  const HexMap* map_ = nullptr;
  int width_ = 0;
  int lane_height_ = 0;
  int lanes_ = 0;
  std::unique_ptr<PathFinder> paths_;
  std::unique_ptr<detail::FreeCellSearch> free_cells_;
  std::vector<int> step_;  // per robot: the sweep step it is working on
};

// E[max of n independent uniform integers in [lo, hi]].
double expected_max_uniform(int n, int lo, int hi);
// The lockstep expectation above, for a width x height map without blocked cells and n robots.
double expected_lockstep_time(int width, int height, int n, int lo, int hi);

}  // namespace hexswarm
