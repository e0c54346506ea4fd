#pragma once
// `cohesive`: hexswarm's own strategy, a flexible front that explores without a global barrier and keeps
// the team one network (docs/cohesive.md).
//
// The team sweeps the map in lanes, boustrophedon, as parallel alignment does, but each row of the
// front moves on its own. A lane is h rows high; every row of a lane has a block of m or m + 1 robots
// side by side (m = robots / h), and the number of lanes is the one that leaves the slowest rows (those
// with m) the least work, reckoned with cohesive.cell_steps, the steps a robot expects a cell to take,
// unless cohesive.robots_per_row sets m (slower, but a row of two keeps its link when one robot fails).
// A robot explores the cell it stands on; the robot at the back of its row's block, once its cell is
// explored, leaps to the first cell beyond the block's front, so that the block advances one cell at a
// time and stays contiguous. What keeps the team one network is the rule for that leap: it is taken
// only if the row's new back stays within `slack` cells of the front of each neighbouring row (as the
// robot believes them), where `slack` is how far a cell of one row may be ahead of a cell of the other
// and still be in radio range (with range 1: 1 or 0, as the hex rows' offsets and the lane's direction
// allow). Of two rows side by side, at most one may then lead past the other, so moves decided together
// never break a link, and a belief that lags only holds a robot back (rows only move forward). At the
// end of a lane the rows wait until the robot believes the whole lane done, and move on together.
//
// Free of deadlock: of the rows furthest behind, one can always move. A row strictly behind both its
// neighbours may always leap; among rows level with each other, the hex offsets leave at least one
// allowed to lead (a path's edges oriented "who may lead" always have a source); a leap across blocked
// cells is allowed to the row furthest behind even when it lands far ahead. Tests: random fronts
// (Cohesive.ALeapNeverCutsTheFrontAndSomeRobotCanAlwaysLeap*) and every shipped scenario
// (Cohesive.NeverStallsOnAnyShippedScenario).
//
// Honest: everything it uses is the robot's belief (its neighbours' cells and claims, the cells it
// believes explored), its own memory (its lane) and the map's layout, which every strategy knows.
// Failures: a robot no longer listed (comm.hello_timeout) holds nobody back; cells it left behind are
// taken after the sweep, as parallel alignment does. A robot that then believes nothing free and hears
// nobody heads back to where it last heard a robot ("regroups").
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "hexswarm/behaviors/cell_choice.hpp"
#include "hexswarm/api/options.hpp"
#include "hexswarm/api/strategy.hpp"

namespace hexswarm {

class Cohesive final : public Strategy {
 public:
  // The scenario's cohesive: section (cell_steps, robots_per_row), as option_schema() declares it.
  static OptionSchema option_schema();
  explicit Cohesive(const Options& options = Options(option_schema()));

  std::string name() const override { return "cohesive"; }
  void reset(const StrategyContext& context) override;
  Command decide(const RobotView& view) override;
  std::map<std::string, std::int64_t> counters() const override;

  // The layout: lanes, rows per lane, and robot r's row in a lane and its rank in its row's block.
  int lanes() const { return lanes_; }
  int lane_height() const { return lane_height_; }
  int row_of(RobotId r) const { return row_of_[r]; }
  int rank_of(RobotId r) const { return rank_of_[r]; }
  // The map row of row k of lane l (the last lane ends at the map's last row).
  int map_row(int lane, int k) const;
  // How far along lane l the cell at column col is (0 at the lane's start edge).
  int along(int lane, int col) const { return lane % 2 == 0 ? col : width_ - 1 - col; }

 private:
  // Where row k of a lane stands in a robot's belief, over the row's listed robots but one (`except`):
  // the back of its block (the smallest `along` of where they will stand: a robot on its way along the
  // row counts at its destination), the front of the cells they stand on, and the front counting the
  // cells they have claimed ahead. `arrived` is false when one of them is not on
  // the row; `present` is false when none is listed.
  struct RowView {
    bool present = false;
    bool arrived = true;
    int back = 0;
    RobotId back_robot = kNoRobot;
    int front_cell = -1;
    int front = -1;
    int on_row = 0;  // how many of them stand on the row
  };
  // `patient`: robots never heard of count as on their way to the row (not arrived).
  RowView row_view(const Belief& b, int lane, int k, RobotId except, bool patient) const;
  // Robot `self`, alone on row k of lane l, may go round the blocked cells ahead of it: every row next to
  // it that its going would cut off, alone on its row and blocked ahead too, has explored its cell, and
  // so on outwards, so that the whole group goes round together (see decide).
  bool detour_group_ready(const Belief& b, int lane, int k, bool patient) const;
  // The cell after row k's front `front` is blocked: its robot must go round.
  bool blocked_ahead(int lane, int k, int front) const;
  // The entry's robot, of row k, is bound for its row of the lane after l (or stands on it, bound nowhere).
  bool left_lane(const TableEntry& e, int lane, int k) const;
  // Some robot of row k the belief lists has left lane l for the next.
  bool row_left(const Belief& b, int lane, int k) const;
  // The map column `along` cells from lane l's start edge.
  int column(int lane, int along_lane) const { return lane % 2 == 0 ? along_lane : width_ - 1 - along_lane; }
  // The first passable cell of row k of lane l at `along` >= from, or kNoCell.
  CellId next_passable(int lane, int k, int from) const;
  // How far a cell of row k may be ahead of one of its neighbour row k2 along the lane and still be in
  // radio range of it.
  int slack(int lane, int k, int k2) const;
  // The path of a leap: along the row, cell by cell, when nothing blocks it (a shortest path that strays
  // into the next row would look, to the others, like a robot that left its row), else a shortest one.
  Command leap(CellId from, int lane, CellId target);
  // Every robot of lane l the belief lists has finished its row or left for the next lane.
  bool lane_done(const Belief& b, int lane);
  bool lane_done_now(const Belief& b, int lane) const;
  Command sweep_over(const RobotView& v);

  struct LaneDone {
    std::uint64_t layout_version = 0;
    int lane = 0;
    bool valid = false;
    bool done = false;
  };
  std::unordered_map<std::uint64_t, LaneDone> lane_done_;  // by Belief::uid
  int cell_steps_;
  int robots_per_row_;
  const HexMap* map_ = nullptr;
  int width_ = 0;
  int lanes_ = 0;
  int lane_height_ = 0;
  int range_ = 1;
  std::vector<int> row_of_, rank_of_;
  std::vector<std::vector<RobotId>> row_members_;  // per row of a lane: its robots, by rank
  std::vector<int> lane_;      // per robot: the lane it is working in (its own memory)
  std::vector<char> placed_;   // per robot: it has been to its place at the start of its lane
  // Per robot: decisions it waited on rows with robots it never heard of; past patience_ (the time to
  // cross the map twice) they hold it back no more.
  std::vector<int> unheard_waits_;
  int patience_ = 0;
  std::unique_ptr<PathFinder> paths_;
  std::unique_ptr<detail::FreeCellSearch> free_cells_;
  std::int64_t leaps_ = 0;
  std::int64_t front_waits_ = 0;
  std::int64_t lane_waits_ = 0;
  std::int64_t gap_leaps_ = 0;
  std::int64_t regroups_ = 0;
};

}  // namespace hexswarm
