#include "hexswarm/engine/site.hpp"

#include <algorithm>
#include <stdexcept>

#include "hexswarm/core/hex.hpp"

namespace hexswarm {

namespace {

// Passable cells reachable from `origin` (or the first passable cell), nearest first, ties by id.
std::vector<CellId> cells_nearest_to(const HexMap& map, CellId origin) {
  if (map.blocked(origin)) {
    // The nearest passable cell as the crow flies: search all cells, blocked ones included.
    CellId best = kNoCell;
    for (CellId c = 0; c < map.cell_count(); ++c)
      if (map.passable(c) && (best == kNoCell || map.distance(origin, c) < map.distance(origin, best))) best = c;
    origin = best;
  }
  const std::vector<int> dist = PathFinder(map).distances_from({origin});
  std::vector<CellId> cells;
  for (CellId c = 0; c < map.cell_count(); ++c)
    if (dist[c] >= 0) cells.push_back(c);
  std::stable_sort(cells.begin(), cells.end(), [&](CellId a, CellId b) { return dist[a] < dist[b]; });
  return cells;
}

// The cells a start prefers, best first: the listed cells; down the west edge column by column
// (consecutive rows of one column are always neighbours); or nearest to the corner or the centre.
std::vector<CellId> preferred_cells(const HexMap& map, StartMode mode, const std::vector<Offset>& listed) {
  std::vector<CellId> out;
  switch (mode) {
    case StartMode::Cells:
      for (const Offset& o : listed) out.push_back(map.id(o));
      break;
    case StartMode::Line:
      for (int col = 0; col < map.width(); ++col)
        for (int row = 0; row < map.height(); ++row)
          if (map.passable(map.id({col, row}))) out.push_back(map.id({col, row}));
      break;
    case StartMode::Corner:
    case StartMode::Center:
      out = cells_nearest_to(map, mode == StartMode::Corner ? 0 : map.id({map.width() / 2, map.height() / 2}));
      break;
  }
  return out;
}

// Read means runnable: passable cells no start reaches would make every run end at max_ticks.
void check_reachable(const Scenario& s, const HexMap& map, const std::vector<CellId>& starts) {
  const std::vector<int> dist = PathFinder(map).distances_from(starts);
  int unreachable = 0;
  for (CellId c = 0; c < map.cell_count(); ++c) unreachable += map.passable(c) && dist[c] < 0;
  if (unreachable > 0)
    throw ScenarioError(s.source + ": error: map.blocked: " + std::to_string(unreachable) +
                        " passable cells cannot be reached from any start cell, so no run could finish");
}

}  // namespace

std::vector<CellId> start_cells(const Scenario& s, const HexMap& map) {
  // Groups are placed in the order listed, each taking the first cells its start prefers that no group
  // before it took: groups that start as the team does fill the team's cells one after the other. Listed
  // cells are taken as listed (robots may share a cell, as they may pass through one).
  const std::vector<CellId> team = preferred_cells(map, s.start, s.start_cells);
  std::vector<char> taken(static_cast<std::size_t>(map.cell_count()), 0);
  std::vector<CellId> out;
  std::size_t team_next = 0;  // the team's cells are handed out in order, across its groups
  for (const RobotGroup& g : s.groups) {
    const std::vector<CellId> own = g.own_start ? preferred_cells(map, g.start, g.start_cells) : std::vector<CellId>{};
    const std::vector<CellId>& cells = g.own_start ? own : team;
    std::size_t own_next = 0;
    std::size_t& next = g.own_start ? own_next : team_next;
    const bool listed = (g.own_start ? g.start : s.start) == StartMode::Cells;
    int placed = 0;
    for (; next < cells.size() && placed < g.count; ++next) {
      if (taken[cells[next]] && !listed) continue;
      taken[cells[next]] = 1;
      out.push_back(cells[next]);
      ++placed;
    }
    if (placed < g.count)
      throw ScenarioError(s.source + ": error: robots.count: only " + std::to_string(placed) +
                          " start cells are free for the " + std::to_string(g.count) + " robots of the " + g.type +
                          " group");
  }
  return out;
}

Site make_site(const Scenario& s) { return make_site(s, build_map(s)); }

Site make_site(const Scenario& s, HexMap map) {
  Site site{std::move(map), {}};
  site.starts = start_cells(s, site.map);
  check_reachable(s, site.map, site.starts);
  return site;
}

void check_site_fits(const Scenario& s, const Site& site) {
  if (site.map.width() != s.width || site.map.height() != s.height ||
      static_cast<int>(site.starts.size()) != s.robot_count())
    throw std::logic_error("a site built for another map or team than scenario '" + s.name + "'");
}

}  // namespace hexswarm
