#pragma once
// The gradual expansion-based exploring approach (GEBEA), sections 4.2-4.3 of the paper.
//
// An expansion for robot r is a cell r believes unexplored, unclaimed and unoccupied, within radio range
// of at least one robot other than r (as r believes robots are placed). An idle robot explores the cell
// it stands on if that is unexplored and free; otherwise it takes its nearest expansion by path length
// (ties: lowest cell id), claims it and goes there, after the router consult.
//
// Where the paper's text has gaps, the choices made here (each counted in counters()):
// - stall ("stall_fallbacks"): a robot with no expansion while it believes unexplored cells remain goes
//   to its nearest believed-unexplored free cell, without the connectivity condition, as frontier would.
//   The paper is silent; waiting instead would stall the team for good once every robot is far from the
//   remaining cells (a corner of the map left behind). With gebea.stall: regroup, a robot that hears
//   nobody at all first walks back to the cell where it last heard a robot ("regroups").
// - consult deadlock: a neighbour raises the alarm only when r's departure would cut it off from some
//   robot other than r (r is the only router between parts of the network, an articulation point). The
//   departing robot itself is not "the network" a neighbour needs, so a pair that only has each other
//   never holds each other. Any connected network of two or more robots has at least two robots that are
//   not the only router for anyone, so some robot can always leave. A robot waiting on an alarm holds
//   no claim, so a robot free to leave can take the cell instead (otherwise the last unexplored cell,
//   claimed by a robot that may not go, deadlocks the team). "consult_waits" counts ticks spent
//   waiting on an alarm; with consult_patience > 0 a robot leaves after that many ticks of alarm
//   ("consult_overrides").
// - strays (section 4.2): a robot that has heard nobody since deployment searches for the group first,
//   along an asterisk of rays from its start cell (gebea.asterisk_radius, doubling each round), and
//   takes part in the search for cells only once it has heard someone or the rays outgrew the map.
// - fragmentation is not prevented beyond the paper's rules, and is measured (connected_fraction,
//   largest_network_share in the summary): the expansion rule puts an arriving robot next to one other
//   robot, and a robot in transit over explored cells may hear nobody.
#include <cstdint>
#include <memory>
#include <vector>

#include "hexswarm/api/options.hpp"
#include "hexswarm/api/strategy.hpp"
#include "hexswarm/behaviors/cell_choice.hpp"

namespace hexswarm {

class Gebea final : public Strategy {
 public:
  // The scenario's gebea: section (gebea.consult, gebea.stall, gebea.consult_patience,
  // gebea.asterisk_radius), as option_schema() declares it.
  static OptionSchema option_schema();
  explicit Gebea(const Options& options = Options(option_schema()));

  std::string name() const override { return "gebea"; }
  void reset(const StrategyContext& context) override;
  Command decide(const RobotView& view) override;
  std::map<std::string, std::int64_t> counters() const override;

  // r's view of whether c is an expansion (exposed for tests of the paper's definition).
  bool is_expansion(const Belief& belief, RobotId self, CellId c) const;
  // r's nearest expansion by path length from `from` (ties: lowest id), or kNoCell.
  CellId nearest_expansion(const Belief& belief, RobotId self, CellId from);

 private:
  // The next cell of r's asterisk search, or kNoCell once r has heard a robot or the search has grown
  // past the map.
  CellId asterisk_target(const Belief& belief, RobotId self, CellId from);
  // Cells free to anyone and in range of some robot the belief lists: everybody's expansions but for the
  // "other than r" condition. Computed once per belief layout (see Belief::layout_version), shared by
  // all robots holding that belief; a cell claimed since is re-checked by the caller.
  const std::vector<CellId>& candidates(const Belief& belief);
  void next_stamp();

  detail::LayoutCache candidates_{1 << 22};  // about 4 million cells over all beliefs: 16 MiB
  std::unique_ptr<detail::FreeCellSearch> free_cells_;

  // The router consult (section 4.3): Off; Alarm, a neighbour alarms when the departing robot is its only
  // router (the paper's words); AlarmAtTarget, a neighbour alarms only when the robot's move to its
  // destination would leave some robot of the network without a route (the paper's "its navigation to a
  // new unexplored cell may cause ... to lose connection", judged at the destination).
  enum class Consult { Off, Alarm, AlarmAtTarget };
  // What a robot does when it has no expansion (the paper is silent): Frontier, go to the nearest cell it
  // believes unexplored and free; Regroup, when it hears nobody, first walk to where it last heard a robot
  // (as the paper's reconnection rule walks to a failed robot's cell), and go frontier otherwise.
  enum class Stall { Frontier, Regroup };
  Consult consult_;
  Stall stall_;
  // Grid steps a robot keeps waiting on a standing alarm before it leaves anyway (0: for as long as the
  // alarm stands); in decisions once reset() knows how many a step holds.
  int consult_patience_steps_;
  int consult_patience_ = 0;
  // A stray's asterisk search: rays along the six hex directions from its start cell, out this many cells
  // and back, doubling after each full asterisk: the paper's "estimated distance to the main group".
  int asterisk_radius_;

  const HexMap* map_ = nullptr;
  int range_ = 1;
  std::unique_ptr<PathFinder> paths_;
  std::vector<int> waited_;  // per robot: consecutive ticks waiting on an alarm
  struct Asterisk {
    CellId origin = kNoCell;
    int ray = 0;
    int radius = 0;
    bool outward = true;
    bool over = false;  // it heard someone, or the rays outgrew the map
  };
  std::vector<Asterisk> asterisk_;
  std::vector<std::uint32_t> mark_;           // per cell: == stamp_ when it is an expansion in the current search
  std::vector<std::uint32_t> looked_around_;  // per cell: == stamp_ once the list being drawn up covers its range
  std::uint32_t stamp_ = 0;
  std::int64_t stall_fallbacks_ = 0;
  std::int64_t consult_waits_ = 0;
  std::int64_t consult_overrides_ = 0;
  std::int64_t idle_waits_ = 0;
  std::int64_t regroups_ = 0;
  std::int64_t asterisk_moves_ = 0;
};

}  // namespace hexswarm
