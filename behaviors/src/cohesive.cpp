#include "hexswarm/behaviors/cohesive.hpp"

#include <algorithm>

#include "hexswarm/api/registry.hpp"

namespace hexswarm {

OptionSchema Cohesive::option_schema() {
  OptionSchema s;
  s.integer("cell_steps", 15, 1, 1000000,
            "the grid steps a robot expects a cell to take to explore, for choosing the lanes (not a measurement: "
            "the strategy never sees the scenario's explore times)");
  s.integer("robots_per_row", 0, 0, 1000000,
            "robots side by side on each row of a lane, at most a third of the map's width (0: the lanes that leave the "
            "slowest rows the least work, by cell_steps); more a row is slower but a row keeps its link when "
            "one of them fails or goes round");
  return s;
}

Cohesive::Cohesive(const Options& o)
    : cell_steps_(static_cast<int>(o.integer("cell_steps"))),
      robots_per_row_(static_cast<int>(o.integer("robots_per_row"))) {}

void Cohesive::reset(const StrategyContext& context) {
  map_ = &context.map;
  width_ = context.map.width();
  range_ = context.radio_range;
  const int n = static_cast<int>(context.start_cells.size());
  const int height = context.map.height();
  lanes_ = 0;
  if (robots_per_row_ > 0) {
    // As many rows a lane as the team fills with robots_per_row each (all on one row if it cannot), but
    // no more robots a row than a third of the map's width, unless the team does not fit otherwise: a
    // robot with no place on its row waits for ever, and rows of two thirds of the width among blocked
    // cells stalled (studies/stall_hunt.py with HUNT_SET="cohesive.robots_per_row=4": 1 of 989 maps).
    const int most = std::max(1, width_ / 3);
    const int fewest_rows = std::max(1, (n + most - 1) / most);  // may exceed the height: the team must fit
    const int rows = std::min(height, std::max(fewest_rows, n / robots_per_row_));
    lanes_ = (height + rows - 1) / rows;
  } else {
    // The lanes that give the slowest rows (those with the fewest robots, m) the least work: with L
    // lanes of h rows, each of their robots explores W x L / m cells and leaps m cells after each, about
    // W x L x (cell_steps + m) / m steps. Of layouts level on that, the one with fewest lanes.
    double best = 0;
    for (int lanes = (height + n - 1) / n; lanes <= height; ++lanes) {
      const int m = n / ((height + lanes - 1) / lanes);
      const double work = static_cast<double>(lanes) * (cell_steps_ + m) / m;
      if (lanes_ == 0 || work < best) {
        lanes_ = lanes;
        best = work;
      }
    }
  }
  lane_height_ = (height + lanes_ - 1) / lanes_;
  const int per_row = n / lane_height_, extra = n % lane_height_;
  row_of_.assign(static_cast<std::size_t>(n), 0);
  rank_of_.assign(static_cast<std::size_t>(n), 0);
  row_members_.assign(static_cast<std::size_t>(lane_height_), {});
  RobotId r = 0;
  for (int k = 0; k < lane_height_; ++k)
    for (int j = 0; j < per_row + (k < extra ? 1 : 0); ++j, ++r) {
      row_of_[r] = k;
      rank_of_[r] = j;
      row_members_[k].push_back(r);
    }
  lane_.assign(static_cast<std::size_t>(n), 0);
  lane_done_.clear();
  unheard_waits_.assign(static_cast<std::size_t>(n), 0);
  placed_.assign(static_cast<std::size_t>(n), 0);
  patience_ = 2 * (width_ + height) * context.ticks_per_step;
  paths_ = std::make_unique<PathFinder>(context.map);
  free_cells_ = std::make_unique<detail::FreeCellSearch>(context.map);
  leaps_ = front_waits_ = lane_waits_ = gap_leaps_ = regroups_ = 0;
}

int Cohesive::map_row(int lane, int k) const {
  const int top = std::min(lane * lane_height_, map_->height() - lane_height_);
  return top + k;
}

CellId Cohesive::next_passable(int lane, int k, int from) const {
  const int row = map_row(lane, k);
  for (int a = std::max(0, from); a < width_; ++a) {
    const CellId c = map_->id({column(lane, a), row});
    if (map_->passable(c)) return c;
  }
  return kNoCell;
}

int Cohesive::slack(int lane, int k, int k2) const {
  // The furthest robot k's cell may be ahead of robot k2's along the lane and still be in radio range,
  // read off the hex geometry mid-lane (it depends only on the rows' parities and the lane's direction).
  const int a = std::min(width_ - 1, width_ / 2 + range_ + 1);
  const CellId mine = map_->id({column(lane, a), map_row(lane, k)});
  int d = 0;
  while (d + 1 <= a &&
         map_->distance(mine, map_->id({column(lane, a - d - 1), map_row(lane, k2)})) <= range_)
    ++d;
  return d;
}

bool Cohesive::left_lane(const TableEntry& e, int lane, int k) const {
  if (lane + 1 >= lanes_) return false;
  // Where it is bound, or where it stands when bound nowhere: the last lane may share rows with the
  // one before, and a robot only passing through a row of the next lane (a detour) has not left.
  const CellId where = e.target != kNoCell ? e.target : e.cell;
  return where != kNoCell && map_->offset(where).row == map_row(lane + 1, k);
}

bool Cohesive::row_left(const Belief& b, int lane, int k) const {
  for (RobotId r : row_members_[k])
    if (b.entry(r).listed && left_lane(b.entry(r), lane, k)) return true;
  return false;
}

Cohesive::RowView Cohesive::row_view(const Belief& b, int lane, int k, RobotId except, bool patient) const {
  RowView view;
  const int row = map_row(lane, k);
  for (RobotId r : row_members_[k]) {
    const TableEntry& e = b.entry(r);
    // A robot whose rank has no place on this lane's row (fewer passable cells than robots) waits the
    // lane out off the row: it is not of the row here.
    if (r == except || next_passable(lane, k, rank_of_[r]) == kNoCell) continue;
    if (!e.listed) {
      // Never heard of: on its way from the deployment, as far as the robot can tell, so it holds the row
      // back while `patient` (a robot that failed before anyone heard it must not hold it for ever).
      if (e.heard < 0 && patient) {
        view.present = true;
        view.arrived = false;
      }
      continue;
    }
    view.present = true;
    if (e.cell == kNoCell || map_->offset(e.cell).row != row) {
      view.arrived = false;
      continue;
    }
    // Where it stands, and where it will stand: a robot leaping to the front counts there already.
    const int a = along(lane, map_->offset(e.cell).col);
    const bool ahead = e.target != kNoCell && map_->offset(e.target).row == row;
    const int dest = ahead ? std::max(a, along(lane, map_->offset(e.target).col)) : a;
    if (view.front_cell < 0 || dest < view.back || (dest == view.back && r < view.back_robot)) {
      view.back = dest;
      view.back_robot = r;
    }
    view.front_cell = std::max(view.front_cell, a);
    view.front = std::max(view.front, dest);
    ++view.on_row;
  }
  return view;
}

bool Cohesive::blocked_ahead(int lane, int k, int front) const {
  return front + 1 < width_ && map_->blocked(map_->id({column(lane, front + 1), map_row(lane, k)}));
}

bool Cohesive::detour_group_ready(const Belief& b, int lane, int k, bool patient) const {
  for (const int dir : {-1, 1})
    for (int k2 = k + dir; k2 >= 0 && k2 < lane_height_; k2 += dir) {
      if (row_left(b, lane, k2)) break;
      const RowView other = row_view(b, lane, k2, kNoRobot, patient);
      if (!other.present) break;
      if (!other.arrived) return false;
      // A row with a robot to spare, or one that goes straight on, keeps its neighbours linked.
      if (other.on_row > 1 || !blocked_ahead(lane, k2, other.front)) break;
      if (!b.explored(map_->id({column(lane, other.front_cell), map_row(lane, k2)}))) return false;
    }
  return true;
}

bool Cohesive::lane_done(const Belief& b, int lane) {
  // Thousands of robots wait at a lane's end, most of them holding the same belief (one per network):
  // the answer is kept per belief and layout. A claim made since (a robot leaving for the next lane)
  // does not change the layout, but the robot's next step does, so a kept "not yet" lasts a tick at most,
  // and "done" never goes back.
  if (lane_done_.size() > 4096) lane_done_.clear();  // beliefs long merged away
  LaneDone& kept = lane_done_[b.uid()];
  if (kept.layout_version == b.layout_version() && kept.lane == lane && kept.valid) return kept.done;
  kept = {b.layout_version(), lane, true, lane_done_now(b, lane)};
  return kept.done;
}

bool Cohesive::lane_done_now(const Belief& b, int lane) const {
  // Every robot of the lane the belief lists has finished its row (it stands on its row's last cell
  // believed explored, its row with nothing ahead) or has already left for the next lane. A row some
  // robot has left is finished: that robot saw it so (and "done" never goes back). Robots that see
  // their mates leave first (at the motion level they decide at different moments) must not find
  // the row unfinished for their absence, and wait for ever.
  for (int k = 0; k < lane_height_; ++k) {
    const RowView row = row_view(b, lane, k, kNoRobot, false);
    const bool row_finished =
        row_left(b, lane, k) || (row.arrived && next_passable(lane, k, row.front + 1) == kNoCell);
    for (RobotId r : row_members_[k]) {
      const TableEntry& e = b.entry(r);
      if (!e.listed || left_lane(e, lane, k)) continue;
      if (!row_finished || !b.explored(e.cell)) return false;
    }
  }
  return true;
}

Command Cohesive::sweep_over(const RobotView& v) {
  // Cells that failed robots left behind: each robot takes the nearest it believes unexplored and free.
  if (detail::should_explore_here(v)) return Command::explore(v.cell);
  const Belief& b = v.belief;
  const CellId left = free_cells_->nearest(*paths_, b, v.self, v.cell);
  if (left != kNoCell) return detail::go_to(*paths_, v.cell, left);
  // Nothing it believes free. Alone, it heads back to the network: to where it last heard a robot
  // (what is left to do, the others know of).
  const CellId back = detail::last_heard_cell(b, v.self, v.cell);
  if (back == kNoCell) return Command::wait();
  ++regroups_;
  return detail::go_to(*paths_, v.cell, back);
}

Command Cohesive::leap(CellId from, int lane, CellId target) {
  std::vector<CellId> path;
  const Offset o = map_->offset(from), t = map_->offset(target);
  const int step = along(lane, t.col) > along(lane, o.col) ? (lane % 2 == 0 ? 1 : -1) : 0;
  for (int col = o.col + step; step != 0 && o.row == t.row; col += step) {
    const CellId c = map_->id({col, o.row});
    if (map_->blocked(c)) return detail::go_to(*paths_, from, target);
    path.push_back(c);
    if (c == target) return Command::move(target, std::move(path));
  }
  return detail::go_to(*paths_, from, target);
}

Command Cohesive::decide(const RobotView& v) {
  int& lane = lane_[v.self];
  if (lane >= lanes_) return sweep_over(v);
  const Belief& b = v.belief;
  const int k = row_of_[v.self];
  const Offset here = map_->offset(v.cell);
  if (!placed_[v.self]) {
    // First to its place at the lane's start, by rank (a row all blocked has none).
    const CellId start = next_passable(lane, k, rank_of_[v.self]);
    if (start != kNoCell && start != v.cell) return detail::go_to(*paths_, v.cell, start);
    placed_[v.self] = start != kNoCell;
    if (start == kNoCell) {
      if (!lane_done(b, lane)) return Command::wait();
      ++lane;
      placed_[v.self] = 0;
      return decide(v);
    }
  }
  const RowView mates = row_view(b, lane, k, v.self, unheard_waits_[v.self] < patience_);
  if (here.row != map_row(lane, k)) {
    // Off its row, a detour round blocked cells cut short (its destination went stale on the way): on to
    // where it was bound, a cell of its row no other robot claims. Sent back to the row's front instead,
    // a robot with no mate on the row went to the row's start and leapt the same detour for ever
    // (studies/stall_hunt.py: 15 of 6,246 maps).
    const CellId bound = b.entry(v.self).target;
    if (v.in_transit && bound != kNoCell && map_->offset(bound).row == map_row(lane, k) &&
        !b.claimed_by_other(bound, v.self))
      return detail::go_to(*paths_, v.cell, bound);
    // Otherwise back to the row's front, or, when its mates have finished the row, to the front's own
    // cell (a row with a robot off it is never finished, and the lane would wait for it for ever).
    CellId back = next_passable(lane, k, mates.front + 1);
    if (back == kNoCell && mates.front >= 0) back = map_->id({column(lane, mates.front), map_row(lane, k)});
    if (back != kNoCell) return detail::go_to(*paths_, v.cell, back);
  }
  if (detail::should_explore_here(v)) return Command::explore(v.cell);
  const int a = along(lane, here.col);
  // A row some mate has left for the next lane is finished (lane_done_now): nothing to leap to.
  const CellId target = row_left(b, lane, k) ? kNoCell : next_passable(lane, k, std::max(a, mates.front) + 1);
  if (target != kNoCell && mates.present &&
      (!mates.arrived || mates.back < a || (mates.back == a && mates.back_robot < v.self))) {
    // Only the back of a whole row leaps (of two level, the lower id). Waiting for mates not on the
    // row uses up the patience too: a mate deployed beyond a blocked cell, out of hearing, is never
    // heard of, and each side would otherwise wait for the other for ever.
    if (!mates.arrived) ++unheard_waits_[v.self];
    return Command::wait();
  }
  if (target == kNoCell) {
    // Its row is finished: on to the next lane once the whole lane is, the rows together.
    if (!lane_done(b, lane)) {
      ++lane_waits_;
      return Command::wait();
    }
    ++lane;
    placed_[v.self] = 0;
    return decide(v);
  }
  // The leap: only if the row's new back stays in range of each neighbouring row's front.
  const int new_back = mates.present ? mates.back : along(lane, map_->offset(target).col);
  const bool gap = new_back > a + 1;
  for (const int k2 : {k - 1, k + 1}) {
    if (k2 < 0 || k2 >= lane_height_) continue;
    if (row_left(b, lane, k2)) continue;  // finished (lane_done_now): it holds nobody back
    const RowView other = row_view(b, lane, k2, kNoRobot, unheard_waits_[v.self] < patience_);
    if (!other.present) continue;
    if (other.arrived) {
      if (next_passable(lane, k2, other.front + 1) == kNoCell) continue;  // finished: holds nobody back
      if (new_back - other.front_cell <= slack(lane, k, k2)) continue;
      if (gap && a <= other.back) continue;  // furthest behind, past blocked cells
    }
    ++front_waits_;
    if (!other.arrived) ++unheard_waits_[v.self];
    return Command::wait();
  }
  // Alone on its row, a robot that goes round blocked cells cuts the rows either side apart (at range 1
  // they are linked only through its row) until it is back on the row. Blocked rows next to each other
  // (a wall) go round together, as a body, once all of them have explored their cells: gone one by one,
  // each would leave the rest cut off.
  if (!mates.present && blocked_ahead(lane, k, a) &&
      !detour_group_ready(b, lane, k, unheard_waits_[v.self] < patience_)) {
    ++front_waits_;
    return Command::wait();
  }
  ++leaps_;
  gap_leaps_ += gap ? 1 : 0;
  return leap(v.cell, lane, target);
}

std::map<std::string, std::int64_t> Cohesive::counters() const {
  return {{"leaps", leaps_},
          {"front_waits", front_waits_},
          {"lane_waits", lane_waits_},
          {"gap_leaps", gap_leaps_},
          {"regroups", regroups_}};
}

StrategyInfo cohesive_info() {
  return {"cohesive", "ours: a flexible front in lanes that keeps the team one network (docs/cohesive.md)",
          Cohesive::option_schema(), [](const Options& o) { return std::make_unique<Cohesive>(o); }};
}

}  // namespace hexswarm
