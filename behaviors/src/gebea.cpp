#include "hexswarm/behaviors/gebea.hpp"

#include "hexswarm/api/registry.hpp"
#include "hexswarm/behaviors/cell_choice.hpp"

namespace hexswarm {

OptionSchema Gebea::option_schema() {
  OptionSchema s;
  s.choice("consult", "alarm", {"off", "alarm", "alarm_at_target"},
           "the router consult before leaving: off; alarm, a neighbour alarms when the robot is its only router; "
           "alarm_at_target, when the move would cut some robot off")
      .choice("stall", "frontier", {"frontier", "regroup"},
              "with no expansion: frontier, the nearest believed-unexplored free cell; regroup, first walk back to "
              "where a robot was last heard")
      .integer("consult_patience", 0, 0, 1000000,
               "grid steps a robot waits on a standing alarm before it leaves anyway; 0: as long as it stands")
      .integer("asterisk_radius", 6, 1, 100000, "cells a stray's first asterisk rays reach; doubled each round");
  return s;
}

Gebea::Gebea(const Options& o)
    : consult_(o.word("consult") == "off"     ? Consult::Off
               : o.word("consult") == "alarm" ? Consult::Alarm
                                              : Consult::AlarmAtTarget),
      stall_(o.word("stall") == "regroup" ? Stall::Regroup : Stall::Frontier),
      consult_patience_steps_(static_cast<int>(o.integer("consult_patience"))),
      asterisk_radius_(static_cast<int>(o.integer("asterisk_radius"))) {}

void Gebea::reset(const StrategyContext& context) {
  map_ = &context.map;
  range_ = context.radio_range;
  consult_patience_ = consult_patience_steps_ * context.ticks_per_step;
  paths_ = std::make_unique<PathFinder>(context.map);
  waited_.assign(context.start_cells.size(), 0);
  asterisk_.clear();
  for (CellId start : context.start_cells) asterisk_.push_back({start, 0, asterisk_radius_, true, false});
  mark_.assign(static_cast<std::size_t>(context.map.cell_count()), 0);
  looked_around_.assign(mark_.size(), 0);
  stamp_ = 0;
  candidates_.clear();
  free_cells_ = std::make_unique<detail::FreeCellSearch>(context.map);
  stall_fallbacks_ = consult_waits_ = consult_overrides_ = idle_waits_ = regroups_ = asterisk_moves_ = 0;
}

bool Gebea::is_expansion(const Belief& belief, RobotId self, CellId c) const {
  if (!map_->passable(c) || !detail::free_to_take(belief, self, c)) return false;
  bool near_other = false;
  map_->for_each_within(c, range_, [&](CellId n) { near_other = near_other || belief.others_at(n, self) > 0; });
  return near_other;
}

CellId Gebea::nearest_expansion(const Belief& b, RobotId self, CellId from) {
  const bool self_listed = b.entry(self).listed;
  if (b.listed_count() - (self_listed ? 1 : 0) == 0) return kNoCell;  // it hears nobody: no expansion
  auto accept = [&](CellId c, int) { return c != from && is_expansion(b, self, c); };
  // Expansions are usually a few cells away: search there first, cell by cell, unless this belief's
  // candidates are known and fewer than the cells that search would test.
  const int near_radius = 4 * range_ + 2;
  const std::vector<CellId>* known = map_->open() ? candidates_.find(b) : nullptr;
  if (known == nullptr || known->size() > static_cast<std::size_t>(3 * near_radius * (near_radius + 1) + 1)) {
    const CellId near = paths_->nearest(from, accept, near_radius);
    if (near != kNoCell) return near;
  }
  // Further out, only cells in range of a believed robot can qualify: take them from the candidates of
  // this belief instead of testing every cell on the way, which is what a robot deep inside a large team
  // would otherwise do at every decision.
  const std::vector<CellId>& cand = candidates(b);
  if (map_->open()) {
    detail::NearestByDistance nearest(*map_, from);
    auto ok = [&](CellId x) { return is_expansion(b, self, x); };
    for (CellId c : cand) nearest.offer(c, ok);
    detail::offer_own(nearest, b, self, ok);
    return nearest.best();
  }
  next_stamp();
  bool any = false;
  for (CellId c : cand) {
    if (c == from || !is_expansion(b, self, c)) continue;
    mark_[c] = stamp_;
    any = true;
  }
  if (!any) return kNoCell;
  return paths_->nearest(from, [&](CellId c, int) { return mark_[c] == stamp_; });
}

void Gebea::next_stamp() {
  if (++stamp_ == 0) {
    std::fill(mark_.begin(), mark_.end(), 0);
    std::fill(looked_around_.begin(), looked_around_.end(), 0);
    stamp_ = 1;
  }
}

const std::vector<CellId>& Gebea::candidates(const Belief& b) {
  // Cells in range of `around` that are free to anyone, each once.
  auto add_near = [&](CellId around, std::vector<CellId>& cells) {
    map_->for_each_within(around, range_, [&](CellId c) {
      if (mark_[c] == stamp_) return;
      mark_[c] = stamp_;
      if (map_->passable(c) && detail::free_to_take(b, kNoRobot, c)) cells.push_back(c);
    });
  };
  auto build = [&](std::vector<CellId>& cells) {
    next_stamp();
    // A quarter of the robots a belief lists share their cell with another (counted at 10,000 robots).
    b.for_each_robot_cell([&](CellId rc) {
      if (looked_around_[rc] == stamp_) return;
      looked_around_[rc] = stamp_;
      add_near(rc, cells);
    });
  };
  // A belief that lists thousands of robots a network lost touch with (until they time out) changes a
  // little each tick: its list then catches up with the openings instead of being drawn up again. Cells
  // that no robot is near any more may stay in it; is_expansion tests every cell taken from it.
  auto catch_up = [&](std::vector<CellId>& cells, std::uint64_t since) {
    next_stamp();
    std::erase_if(cells, [&](CellId c) {
      if (mark_[c] == stamp_ || !detail::free_to_take(b, kNoRobot, c)) return true;
      mark_[c] = stamp_;
      return false;
    });
    return b.for_each_opening_since(since, [&](CellId c) { add_near(c, cells); });
  };
  return candidates_.get(b, build, catch_up);
}

CellId Gebea::asterisk_target(const Belief& b, RobotId self, CellId from) {
  Asterisk& a = asterisk_[self];
  if (a.over) return kNoCell;
  // Heard anyone, ever? Then it is no stray (one that loses the network later follows the stall rule).
  if (b.listed_count() - (b.entry(self).listed ? 1 : 0) > 0) a.over = true;
  for (RobotId r = 0; !a.over && r < b.robot_count(); ++r) a.over = r != self && b.entry(r).heard >= 0;
  for (int guard = 0; !a.over && guard < 16; ++guard) {
    // The end of the current ray: `radius` steps from the origin, cut short by the map's edge or rubble.
    Axial h = map_->axial(a.origin);
    CellId end = a.origin;
    for (int i = 0; i < a.radius; ++i) {
      h = {h.q + kDirections[a.ray].q, h.r + kDirections[a.ray].r};
      const Offset o = to_offset(h);
      if (!map_->contains(o) || map_->blocked(map_->id(o))) break;
      end = map_->id(o);
    }
    const CellId target = a.outward ? end : a.origin;
    if (target != from) return target;
    if (a.outward) {
      a.outward = false;
    } else {
      a.outward = true;
      if (++a.ray == 6) {
        a.ray = 0;
        a.radius *= 2;
        a.over = a.radius > 2 * (map_->width() + map_->height());  // rays longer than the map find nothing new
      }
    }
  }
  return kNoCell;
}

Command Gebea::decide(const RobotView& v) {
  if (const CellId ray = asterisk_target(v.belief, v.self, v.cell); ray != kNoCell) {
    ++asterisk_moves_;
    return detail::go_to(*paths_, v.cell, ray);
  }
  if (detail::should_explore_here(v)) {
    waited_[v.self] = 0;
    return Command::explore(v.cell);
  }
  const Belief& b = v.belief;
  CellId target = nearest_expansion(b, v.self, v.cell);
  if (target == kNoCell && stall_ == Stall::Regroup) {
    if (const CellId back = detail::last_heard_cell(b, v.self, v.cell); back != kNoCell) {
      ++regroups_;
      waited_[v.self] = 0;
      return detail::go_to(*paths_, v.cell, back);
    }
  }
  if (target == kNoCell) {
    target = free_cells_->nearest(*paths_, b, v.self, v.cell);
    if (target == kNoCell) {
      ++idle_waits_;  // every cell it believes unexplored is someone else's: nothing to do for now
      return Command::wait();
    }
    ++stall_fallbacks_;
  }
  // The router consult happens before leaving a cell, not on the way.
  const bool alarm = consult_ != Consult::Off && !v.in_transit &&
                     v.sensors.departure_alarm(v.self, consult_ == Consult::AlarmAtTarget ? target : kNoCell);
  if (alarm) {
    if (consult_patience_ == 0 || waited_[v.self] < consult_patience_) {
      ++waited_[v.self];
      ++consult_waits_;
      // Waiting releases the claim: a robot held by an alarm must not also hold a cell that a robot free
      // to leave could take (the last unexplored cell, claimed by a robot that may not go, would
      // otherwise deadlock the whole team).
      return Command::wait();
    }
    ++consult_overrides_;
  }
  waited_[v.self] = 0;
  return detail::go_to(*paths_, v.cell, target);
}

std::map<std::string, std::int64_t> Gebea::counters() const {
  return {{"stall_fallbacks", stall_fallbacks_},
          {"consult_waits", consult_waits_},
          {"consult_overrides", consult_overrides_},
          {"idle_waits", idle_waits_},
          {"regroups", regroups_},
          {"asterisk_moves", asterisk_moves_}};
}

StrategyInfo gebea_info() {
  return {"gebea", "the paper's gradual expansion-based exploring approach, its gaps filled as docs/model.md says",
          Gebea::option_schema(), [](const Options& o) { return std::make_unique<Gebea>(o); }};
}

}  // namespace hexswarm
