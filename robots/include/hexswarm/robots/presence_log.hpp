#pragma once
// Per cell, the robots that some belief of a team may place there (or that may claim it): every place a
// Belief takes a listed entry with is noted here, with the newest tick it was heard there. "Which robots
// does this belief place on c" then reads the few robots noted at c and checks each in that belief's own
// table, where each belief would otherwise keep an index of its own, update it at every change of its
// table, and copy it whenever a network splits: under network sharing, thousands of beliefs hold mostly
// the same places.
//
// One log serves all the beliefs of a team (their copies share it). The notes a robot left behind are
// dropped once the horizon (before which no belief lists anything) passes them; its newest stays.
#include <absl/container/inlined_vector.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <utility>
#include <vector>

#include "hexswarm/core/ids.hpp"

namespace hexswarm {

class PresenceLog {
 public:
  PresenceLog(int cells, int robots);

  // Some belief lists r at c, heard at tick `heard`.
  void note(RobotId r, CellId c, Tick heard) {
    if (c != current_[r]) {
      note_elsewhere(r, c, heard);
      return;
    }
    last_[r] = std::max(last_[r], heard);  // the common case: a hello from where it was
  }
  // Calls f(robot) once for every robot noted at c since the horizon, and maybe for some noted earlier,
  // in no particular order: a superset of those any belief lists at c.
  template <class F>
  void for_each_noted(CellId c, F&& f) const {
    if ((noted_[word(c)] & bit(c)) == 0) return;  // most cells: nobody noted, and the bit set is in cache
    for (const Note& n : at_[c]) f(n.robot);
  }
  // No belief lists an entry heard before `t` any more (ticks only move forwards).
  void forget_before(Tick t);

 private:
  struct Note {
    RobotId robot;
    Tick last;  // the newest tick it was heard at this cell; for the cell it is noted at now, see last_
  };
  using Notes = absl::InlinedVector<Note, 2>;
  static Notes::iterator find(Notes& notes, RobotId r) {
    return std::find_if(notes.begin(), notes.end(), [r](const Note& n) { return n.robot == r; });
  }
  void note_elsewhere(RobotId r, CellId c, Tick heard);
  // The note of r at c, made if there is none.
  Note& note_at(CellId c, RobotId r, Tick heard);
  void drop_stale(CellId c);
  Tick last_heard(CellId c, const Note& n) const { return current_[n.robot] == c ? last_[n.robot] : n.last; }
  static std::size_t word(CellId c) { return static_cast<std::size_t>(c) >> 6; }
  static std::uint64_t bit(CellId c) { return std::uint64_t{1} << (static_cast<unsigned>(c) & 63U); }

  // Per cell, held in place up to two notes (no more room than a std::vector takes): a query about a
  // cell then reads one place, where most cells hold a note or two.
  std::vector<Notes> at_;
  std::vector<std::uint64_t> noted_;  // bit c % 64 of word c / 64: at_[c] is not empty
  // (cell, tick) for every note that stopped being a robot's newest, or was noted late as an older one:
  // once the horizon passes the tick, that cell's notes are checked for staleness.
  std::deque<std::pair<CellId, Tick>> retired_;
  // Per robot, the cell of its newest note and when it was last heard there: a robot's hellos mostly
  // repeat where it is, and those then cost an array write, not a search through a cell's notes.
  std::vector<CellId> current_;
  std::vector<Tick> last_;
  Tick horizon_ = std::numeric_limits<Tick>::min();
};

// Where the beliefs of a team may place its robots, and which cells they may have them claim.
struct Whereabouts {
  Whereabouts(int cells, int robots) : standing(cells, robots), claiming(cells, robots) {}
  void forget_before(Tick t) {
    standing.forget_before(t);
    claiming.forget_before(t);
  }
  PresenceLog standing;
  PresenceLog claiming;
};

}  // namespace hexswarm
