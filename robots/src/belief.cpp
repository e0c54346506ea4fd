#include "hexswarm/robots/belief.hpp"

#include <algorithm>
#include <bit>
#include <limits>

namespace hexswarm {

const char* period_name(Period p) {
  switch (p) {
    case Period::Exploring:
      return "exploring";
    case Period::Arriving:
      return "arriving";
    case Period::Planning:
      return "planning";
    case Period::Approaching:
      return "approaching";
    case Period::Solving:
      return "solving";
  }
  return "?";
}

Belief::Belief(int cells, int robots, std::shared_ptr<Whereabouts> team)
    : cells_(cells),
      heard_total_(-static_cast<std::int64_t>(robots)),
      explored_((static_cast<std::size_t>(cells) + 63) / 64),
      fresh_(static_cast<std::size_t>(robots), freshness(-1, 0, false)),
      place_(static_cast<std::size_t>(robots)),
      listed_((static_cast<std::size_t>(robots) + 63) / 64),
      whereabouts_(std::move(team)) {}

bool Belief::mark_explored(CellId c) {
  const std::uint64_t mask = std::uint64_t{1} << bit(c);
  if (explored_[word(c)] & mask) return false;
  explored_.writable(word(c)) |= mask;
  ++explored_count_;
  ++layout_version_;
  return true;
}

void Belief::index(RobotId r, int sign) {
  if (!listed_in(fresh_[r])) return;
  ListedBlock& block = listed_[word(r)];
  const std::uint64_t mask = std::uint64_t{1} << bit(r);
  if (sign > 0) {
    block.mask |= mask;
    block.oldest = std::min(block.oldest, heard_in(fresh_[r]));
  } else {
    block.mask &= ~mask;
  }
  listed_count_ += sign;
  if (!whereabouts_) count(place_[r], sign);
}

void Belief::count(const Place& p, int sign) {
  auto add = [sign](absl::flat_hash_map<CellId, std::int32_t>& m, CellId c) {
    if (sign > 0) {
      ++m[c];
      return;
    }
    const auto it = m.find(c);  // a listed entry's cells are counted: it is there
    if (--it->second == 0) m.erase(it);
  };
  if (p.cell != kNoCell) add(robots_at_, p.cell);
  if (p.target != kNoCell) add(claim_count_, p.target);
}

void Belief::open(CellId c) {
  if (!openings_.wanted) return;
  // Past about one opening per robot, drawing a list up afresh costs less than catching up: no list
  // will catch up with this one either.
  if (openings_.cells.size() >= static_cast<std::size_t>(robot_count()) + 64) {
    forget_openings();
    return;
  }
  openings_.cells.push_back(c);
}

void Belief::forget_openings() {
  // One position past the end, so that a list brought up to date just now cannot catch up either.
  openings_.base += openings_.cells.size() + 1;
  openings_.cells.clear();
  openings_.wanted = false;  // no list can catch up past this point: none need recording until one is drawn
}

bool Belief::note_task(const TaskSeen& t) {
  const auto [at, fresh] = task_index_.try_emplace(task_key(t), static_cast<std::uint32_t>(tasks_seen_.size()));
  if (fresh) {
    tasks_seen_.push_back(t);
    return true;
  }
  TaskSeen* known = &tasks_seen_[at->second];
  if (known->closed || !t.closed) return false;
  known->closed = true;
  return true;
}

bool Belief::learn(RobotId r, const TableEntry& e) {
  const std::uint64_t k = freshness(e.heard, e.seq, e.listed);
  if (k <= fresh_[r]) return false;  // equal freshness: the same entry
  take(r, k, {e.cell, e.target, e.activity, e.period}, false);
  return true;
}

void Belief::take(RobotId r, std::uint64_t k, const Place& e, bool noted) {
  const Place old = place_[r];
  const bool was_listed = listed(r);
  const bool now_listed = listed_in(k);
  heard_total_ += heard_in(k) - heard_in(fresh_[r]);
  if (now_listed) {
    const Tick heard = heard_in(k);
    oldest_heard_ = std::min(oldest_heard_, heard);
    if (whereabouts_ && !noted && e.cell != kNoCell) whereabouts_->standing.note(r, e.cell, heard);
    if (whereabouts_ && !noted && e.target != kNoCell) whereabouts_->claiming.note(r, e.target, heard);
  }
  if (e.cell == old.cell && e.target == old.target && now_listed == was_listed) {
    fresh_[r] = k;  // only fresher: the indexes stay as they are (the common case, every hello)
    place_[r] = e;
    return;
  }
  const bool claim_released = was_listed && old.target != kNoCell && (!now_listed || e.target != old.target);
  const bool moved = e.cell != old.cell || now_listed != was_listed;
  if (moved || claim_released) ++layout_version_;
  if (moved && was_listed && old.cell != kNoCell) open(old.cell);
  if (moved && now_listed && e.cell != kNoCell) open(e.cell);
  if (claim_released) open(old.target);
  index(r, -1);
  fresh_[r] = k;
  place_[r] = e;
  index(r, +1);
}

int Belief::delist_unheard_since(Tick cutoff, RobotId keep, std::vector<RobotId>* delisted) {
  // Nobody listed was heard before oldest_heard_: a sweep would find nothing (the common case: a store
  // whose listed robots all said hello within the timeout).
  if (cutoff <= oldest_heard_) return 0;
  expired_.clear();
  Tick oldest = std::numeric_limits<Tick>::max();
  for (std::size_t j = 0; j < listed_.size(); ++j) {
    ListedBlock& block = listed_[j];
    if (block.mask == 0) continue;
    if (block.oldest < cutoff) {
      Tick stays = std::numeric_limits<Tick>::max();
      for (std::uint64_t m = block.mask; m; m &= m - 1) {
        const auto r = static_cast<RobotId>(j * 64 + static_cast<std::size_t>(__builtin_ctzll(m)));
        const Tick heard = heard_in(fresh_[r]);
        if (heard < cutoff && r != keep)
          expired_.push_back(r);
        else
          stays = std::min(stays, heard);
      }
      block.oldest = stays;
    }
    oldest = std::min(oldest, block.oldest);
  }
  oldest_heard_ = oldest;
  const int n = static_cast<int>(expired_.size());
  if (n == 0) return 0;
  ++layout_version_;
  // A part that split off a large network drops thousands of entries at once: lists drawn up before are
  // then mostly stale, and better drawn up afresh than caught up with thousands of openings.
  const bool most = 2 * n > listed_count_;
  if (most) forget_openings();
  for (RobotId r : expired_) {
    if (!most && openings_.wanted) {
      const Place& e = place_[r];
      if (e.cell != kNoCell) open(e.cell);
      if (e.target != kNoCell) open(e.target);
    }
    index(r, -1);
    fresh_[r] |= 1U;
  }
  if (delisted) delisted->insert(delisted->end(), expired_.begin(), expired_.end());
  expired_.clear();  // so that a copy of this belief does not copy it
  return n;
}

int Belief::claims_on(CellId c) const {
  const auto it = claim_count_.find(c);
  return it == claim_count_.end() ? 0 : it->second;
}

bool Belief::claimed_by_other(CellId c, RobotId self) const {
  const bool self_claims = claims_listed(self, c);
  if (!whereabouts_ && claims_on(c) == (self_claims ? 1 : 0)) return false;  // nobody else claims c
  if (!self_claims) {  // any claim stands against a robot that has none on c
    if (!whereabouts_) return true;
    bool claimed = false;
    whereabouts_->claiming.for_each_noted(c, [&](RobotId r) { claimed = claimed || claims_listed(r, c); });
    return claimed;
  }
  return rival_claimant(c, self) != kNoRobot;
}

int Belief::robots_at(CellId c) const {
  if (!whereabouts_) {
    const auto it = robots_at_.find(c);
    return it == robots_at_.end() ? 0 : it->second;
  }
  int n = 0;
  whereabouts_->standing.for_each_noted(c, [&](RobotId r) { n += stands_on(r, c); });
  return n;
}

RobotId Belief::rival_claimant(CellId c, RobotId self) const {
  // Of the others that claim c, one standing on it first, then the lowest id: found among the robots
  // noted at c, or, for a belief alone, among all it lists once its counts say someone else claims c
  // (only callers that need the id, or a conflict of two claims, get there often enough to matter).
  RobotId best = kNoRobot;
  bool best_on_cell = false;
  auto consider = [&](RobotId r) {
    if (r == self || !claims_listed(r, c)) return;
    const bool on_cell = place_[r].cell == c;
    if (best == kNoRobot || (on_cell && !best_on_cell) || (on_cell == best_on_cell && r < best)) {
      best = r;
      best_on_cell = on_cell;
    }
  };
  if (whereabouts_)
    whereabouts_->claiming.for_each_noted(c, consider);
  else if (claims_on(c) > (claims_listed(self, c) ? 1 : 0))
    for_each_listed(consider);
  if (best == kNoRobot || self == kNoRobot) return best;
  // self keeps the cell if its own claim takes precedence over the best rival's.
  if (claims_listed(self, c)) {
    const bool self_on_cell = place_[self].cell == c;
    if ((self_on_cell && !best_on_cell) || (self_on_cell == best_on_cell && self < best)) return kNoRobot;
  }
  return best;
}

bool Belief::merge(const Belief& other, RobotId self) {
  bool changed = false;
  // Blocks both still share hold the same; of the others, a block of this belief's that holds nothing
  // `other`'s does not is replaced by other's, so that the two share it again.
  for (std::size_t j = 0; j < explored_.block_count(); ++j) {
    if (explored_.shares_block(j, other.explored_)) continue;
    const auto& mine = explored_.block(j);
    const auto& theirs = other.explored_.block(j);
    int added = 0;
    bool subset = true;
    for (std::size_t w = 0; w < mine.size(); ++w) {
      if (const std::uint64_t add = theirs[w] & ~mine[w]) added += std::popcount(add);
      subset = subset && (mine[w] & ~theirs[w]) == 0;
    }
    if (added == 0) continue;
    explored_count_ += added;
    changed = true;
    ++layout_version_;
    if (subset) {
      explored_.share_block(j, other.explored_);
      continue;
    }
    auto& words = explored_.writable_block(j);
    for (std::size_t w = 0; w < words.size(); ++w) words[w] |= theirs[w];
  }
  // What a belief of the same team lists is noted in the log they share already.
  const bool noted = whereabouts_ && other.whereabouts_ == whereabouts_;
  for (RobotId r = 0; r < robot_count(); ++r) {
    if (other.fresh_[r] <= fresh_[r] || r == self) continue;
    take(r, other.fresh_[r], other.place_[r], noted);
    changed = true;
  }
  for (const TaskSeen& t : other.tasks_seen_) changed |= note_task(t);
  return changed;
}

namespace {

std::string entry_text(const TableEntry& e) {
  return "{cell " + std::to_string(e.cell) + ", target " + std::to_string(e.target) + ", heard " +
         std::to_string(e.heard) + ", seq " + std::to_string(e.seq) + ", activity " +
         std::to_string(static_cast<int>(e.activity)) + ", period " + period_name(e.period) +
         (e.listed ? ", listed}" : ", de-listed}");
}

}  // namespace

std::string first_difference(const Belief& a, const Belief& b) {
  if (a.cell_count() != b.cell_count() || a.robot_count() != b.robot_count()) return "beliefs of other sizes";
  for (CellId c = 0; c < a.cell_count(); ++c)
    if (a.explored(c) != b.explored(c))
      return "cell " + std::to_string(c) + " is " + (a.explored(c) ? "" : "not ") + "known explored in the first";
  for (RobotId r = 0; r < a.robot_count(); ++r)
    if (a.entry(r) != b.entry(r))
      return "robot " + std::to_string(r) + "'s entry: " + entry_text(a.entry(r)) + " against " + entry_text(b.entry(r));
  auto by_cell = [](std::vector<TaskSeen> seen) {
    std::sort(seen.begin(), seen.end(),
              [](const TaskSeen& x, const TaskSeen& y) { return std::pair(x.cell, x.found_at) < std::pair(y.cell, y.found_at); });
    return seen;
  };
  const std::vector<TaskSeen> ta = by_cell(a.tasks_seen()), tb = by_cell(b.tasks_seen());
  for (std::size_t i = 0; i < std::max(ta.size(), tb.size()); ++i)
    if (i >= ta.size() || i >= tb.size() || !(ta[i] == tb[i]))
      return "tasks seen: " + std::to_string(ta.size()) + " against " + std::to_string(tb.size()) +
             (i < ta.size() && i < tb.size() ? ", the one at cell " + std::to_string(std::min(ta[i].cell, tb[i].cell)) +
                                                   " differs"
                                             : "");
  return "";
}

}  // namespace hexswarm
