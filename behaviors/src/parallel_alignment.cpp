#include "hexswarm/behaviors/parallel_alignment.hpp"

#include <algorithm>
#include <cmath>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/behaviors/cell_choice.hpp"

namespace hexswarm {

void ParallelAlignment::reset(const StrategyContext& context) {
  map_ = &context.map;
  width_ = context.map.width();
  const int n = static_cast<int>(context.start_cells.size());
  lane_height_ = std::min(n, context.map.height());
  lanes_ = (context.map.height() + lane_height_ - 1) / lane_height_;
  paths_ = std::make_unique<PathFinder>(context.map);
  free_cells_ = std::make_unique<detail::FreeCellSearch>(context.map);
  step_.assign(static_cast<std::size_t>(n), 0);
}

CellId ParallelAlignment::slot(int member, int step) const {
  if (member >= lane_height_ || step >= steps()) return kNoCell;
  const int lane = step / width_;
  const int along = step % width_;
  const int col = lane % 2 == 0 ? along : width_ - 1 - along;
  const int row = lane * lane_height_ + member;
  if (row >= map_->height()) return kNoCell;
  return map_->id({col, row});
}

bool ParallelAlignment::step_done(const Belief& belief, int step) const {
  for (int m = 0; m < lane_height_; ++m) {
    const CellId c = slot(m, step);
    // Only members the robot still hears hold the line up: one de-listed (unheard for
    // comm.hello_timeout ticks) is no longer waited for, or a line broken by a wall would wait forever.
    if (!belief.entry(m).listed) continue;
    if (c != kNoCell && map_->passable(c) && !belief.explored(c)) return false;
  }
  return true;
}

Command ParallelAlignment::decide(const RobotView& v) {
  int& step = step_[v.self];
  while (step < steps() && step_done(v.belief, step)) ++step;
  if (step >= steps()) {
    // The sweep is over. Cells a failed (or unheard) member left behind are still unexplored: each
    // robot takes the nearest such cell it knows of, until none is left.
    if (detail::should_explore_here(v)) return Command::explore(v.cell);
    const CellId left = free_cells_->nearest(*paths_, v.belief, v.self, v.cell);
    return left == kNoCell ? Command::wait() : detail::go_to(*paths_, v.cell, left);
  }
  const CellId mine = slot(v.self, step);
  if (mine == kNoCell || map_->blocked(mine)) return Command::wait();  // spare, or nothing here: wait for the line
  if (mine != v.cell) return detail::go_to(*paths_, v.cell, mine);
  if (detail::should_explore_here(v)) return Command::explore(v.cell);
  return Command::wait(mine);  // own cell done (or being done): wait for the slowest member
}

double expected_max_uniform(int n, int lo, int hi) {
  // E[max] = lo + sum over k in (lo, hi] of P(max >= k) = lo + sum (1 - ((k - lo) / span)^n).
  const double span = hi - lo + 1;
  double e = lo;
  for (int k = lo + 1; k <= hi; ++k) e += 1.0 - std::pow((k - lo) / span, n);
  return e;
}

double expected_lockstep_time(int width, int height, int n, int lo, int hi) {
  const int lane_height = std::min(n, height);
  const int lanes = (height + lane_height - 1) / lane_height;
  double total = 0;
  for (int lane = 0; lane < lanes; ++lane) {
    const int members = std::min(lane_height, height - lane * lane_height);
    total += width * (expected_max_uniform(members, lo, hi) + 1.0) - 1.0;
  }
  return total + (lanes - 1) * lane_height;
}

StrategyInfo parallel_alignment_info() {
  return {"parallel_alignment",
          "reconstruction: the original text (Schlecht, Altenburg et al. 2003) is not available; see docs/model.md",
          {},
          [](const Options&) { return std::make_unique<ParallelAlignment>(); }};
}

}  // namespace hexswarm
