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

Belief::Belief(int cells, int robots)
    : cells_(cells),
      explored_((static_cast<std::size_t>(cells) + 63) / 64),
      fresh_(static_cast<std::size_t>(robots), freshness(-1, 0, false)),
      place_(static_cast<std::size_t>(robots)),
      listed_((static_cast<std::size_t>(robots) + 63) / 64) {}

bool Belief::mark_explored(CellId c) {
  const std::uint64_t mask = std::uint64_t{1} << bit(c);
  if (explored_[word(c)] & mask) return false;
  explored_.writable(word(c)) |= mask;
  ++explored_count_;
  ++layout_version_;
  return true;
}

void Belief::index(RobotId r, int sign) {
  if (!listed(r)) return;
  ListedBlock& block = listed_[word(r)];
  const std::uint64_t mask = std::uint64_t{1} << bit(r);
  if (sign > 0) {
    block.mask |= mask;
    block.oldest = std::min(block.oldest, heard_in(fresh_[r]));
  } else {
    block.mask &= ~mask;
  }
  count_in_indexes(place_[r], sign);
}

void Belief::count_in_indexes(const Place& e, int sign) {
  listed_count_ += sign;
  auto count = [sign](absl::flat_hash_map<CellId, std::int32_t>& m, CellId c) {
    if (sign > 0) {
      ++m[c];
      return;
    }
    const auto it = m.find(c);  // a listed entry's cells are counted: it is there
    if (--it->second == 0) m.erase(it);
  };
  if (e.cell != kNoCell) count(robots_at_, e.cell);
  if (e.target != kNoCell) count(claim_count_, e.target);
}

void Belief::open(CellId c) {
  // Past about one opening per robot, drawing a list up afresh costs less than catching up.
  if (openings_.cells.size() >= static_cast<std::size_t>(robot_count()) + 64) forget_openings();
  openings_.cells.push_back(c);
}

void Belief::forget_openings() {
  // One position past the end, so that a list brought up to date just now cannot catch up either.
  openings_.base += openings_.cells.size() + 1;
  openings_.cells.clear();
}

bool Belief::note_task(const TaskSeen& t) {
  const auto known =
      std::find_if(tasks_seen_.begin(), tasks_seen_.end(), [&](const TaskSeen& k) { return k.cell == t.cell; });
  if (known == tasks_seen_.end()) {
    tasks_seen_.push_back(t);
    return true;
  }
  if (known->solved || !t.solved) return false;
  known->solved = true;
  return true;
}

bool Belief::learn(RobotId r, const TableEntry& e) {
  const std::uint64_t k = freshness(e.heard, e.seq, e.listed);
  if (k <= fresh_[r]) return false;  // equal freshness: the same entry
  take(r, k, {e.cell, e.target, e.activity, e.period});
  return true;
}

void Belief::take(RobotId r, std::uint64_t k, const Place& e) {
  const Place old = place_[r];
  const bool was_listed = listed(r);
  const bool now_listed = listed_in(k);
  if (now_listed) oldest_heard_ = std::min(oldest_heard_, heard_in(k));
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
  // A part that split off a large network drops thousands of entries at once: then rebuilding the
  // indexes from the few that stay is cheaper than taking each one out.
  if (2 * n > listed_count_) {
    forget_openings();  // lists drawn up before are mostly stale now: better drawn up afresh
    for (RobotId r : expired_) {
      listed_[word(r)].mask &= ~(std::uint64_t{1} << bit(r));
      fresh_[r] |= 1U;
    }
    robots_at_.clear();
    claim_count_.clear();
    listed_count_ = 0;
    for_each_listed([&](RobotId r) { count_in_indexes(place_[r], +1); });
  } else {
    for (RobotId r : expired_) {
      const Place& e = place_[r];
      if (e.cell != kNoCell) open(e.cell);
      if (e.target != kNoCell) open(e.target);
      index(r, -1);
      fresh_[r] |= 1U;
    }
  }
  if (delisted) delisted->insert(delisted->end(), expired_.begin(), expired_.end());
  expired_.clear();  // so that a copy of this belief does not copy it
  return n;
}

bool Belief::claimed_by_other(CellId c, RobotId self) const {
  const auto it = claim_count_.find(c);
  const int claims = it == claim_count_.end() ? 0 : it->second;
  const bool self_claims = claims_listed(self, c);
  if (!self_claims) return claims > 0;  // any claim stands against a robot that has none on c
  return claims > 1 && rival_claimant(c, self) != kNoRobot;
}

int Belief::robots_at(CellId c) const {
  const auto it = robots_at_.find(c);
  return it == robots_at_.end() ? 0 : it->second;
}

RobotId Belief::rival_claimant(CellId c, RobotId self) const {
  const auto it = claim_count_.find(c);
  const int claims = it == claim_count_.end() ? 0 : it->second;
  const bool self_claims = claims_listed(self, c);
  if (claims - (self_claims ? 1 : 0) == 0) return kNoRobot;
  // Someone else claims c. Finding who (and whether self's claim takes precedence) means reading the
  // table; only callers that need the id, or a conflict of two claims, get here often enough to matter.
  RobotId best = kNoRobot;
  bool best_on_cell = false;
  for_each_listed([&](RobotId r) {
    const Place& e = place_[r];
    if (r == self || e.target != c) return;
    const bool on_cell = e.cell == c;
    if (best == kNoRobot || (on_cell && !best_on_cell)) {
      best = r;  // ids come in increasing order: of equals, the first is the lowest
      best_on_cell = on_cell;
    }
  });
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
  for (RobotId r = 0; r < robot_count(); ++r) {
    if (other.fresh_[r] <= fresh_[r] || r == self) continue;
    take(r, other.fresh_[r], other.place_[r]);
    changed = true;
  }
  for (const TaskSeen& t : other.tasks_seen_) changed |= note_task(t);
  return changed;
}

}  // namespace hexswarm
