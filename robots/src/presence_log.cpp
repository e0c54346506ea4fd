#include "hexswarm/robots/presence_log.hpp"

#include <algorithm>

namespace hexswarm {

PresenceLog::PresenceLog(int cells, int robots)
    : at_(static_cast<std::size_t>(cells)),
      noted_((static_cast<std::size_t>(cells) + 63) / 64),
      current_(static_cast<std::size_t>(robots), kNoCell),
      last_(static_cast<std::size_t>(robots), std::numeric_limits<Tick>::min()) {}

void PresenceLog::note_elsewhere(RobotId r, CellId c, Tick heard) {
  if (heard < last_[r]) {  // an older place, heard of late: it stays an older place
    Note& n = note_at(c, r, heard);
    n.last = std::max(n.last, heard);
    retired_.emplace_back(c, n.last);
    return;
  }
  // The robot's newest place: the one it leaves keeps when it was last heard there.
  if (current_[r] != kNoCell) {
    find(at_[current_[r]], r)->last = last_[r];
    retired_.emplace_back(current_[r], last_[r]);
  }
  const Tick before = note_at(c, r, heard).last;
  current_[r] = c;
  last_[r] = std::max(before, heard);
}

void PresenceLog::forget_before(Tick t) {
  horizon_ = t;
  // Notes retired in about the order they were heard: the cells whose notes may all be stale now.
  while (!retired_.empty() && retired_.front().second < t) {
    drop_stale(retired_.front().first);
    retired_.pop_front();
  }
}

void PresenceLog::drop_stale(CellId c) {
  auto& notes = at_[c];
  const auto stale = std::remove_if(notes.begin(), notes.end(), [&](const Note& n) {
    if (last_heard(c, n) >= horizon_) return false;
    if (current_[n.robot] == c) {  // its newest place is forgotten with it
      current_[n.robot] = kNoCell;
      last_[n.robot] = std::numeric_limits<Tick>::min();
    }
    return true;
  });
  notes.erase(stale, notes.end());
  if (notes.empty()) noted_[word(c)] &= ~bit(c);
}

PresenceLog::Note& PresenceLog::note_at(CellId c, RobotId r, Tick heard) {
  Notes& notes = at_[c];
  if (const auto it = find(notes, r); it != notes.end()) return *it;
  noted_[word(c)] |= bit(c);
  notes.push_back({r, heard});
  return notes.back();
}

}  // namespace hexswarm
