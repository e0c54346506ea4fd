#pragma once
// Where a run takes place: the scenario's map and its robots' start cells. Built once from a scenario
// (the reader builds it while checking the scenario) and shared by every run of it: a comparison's
// seeds and strategies, or a Python session's runs, do not change it.
#include <memory>
#include <vector>

#include "hexswarm/api/scenario.hpp"

namespace hexswarm {

struct Site {
  HexMap map;
  std::vector<CellId> starts;  // in robot id order, per robots.start
};

// The site of `s` on `map` (build_map(s) when not given). Throws ScenarioError when no run of the
// scenario could start or finish: fewer free start cells than robots, or passable cells no start reaches.
Site make_site(const Scenario& s);
Site make_site(const Scenario& s, HexMap map);

// Start cells in robot id order, per robots.start (throws as make_site when they do not fit).
std::vector<CellId> start_cells(const Scenario& s, const HexMap& map);

// Throws std::logic_error when `site` cannot be the site of `s` (another map size or team size): a
// caller changed the scenario's map or team after building its site.
void check_site_fits(const Scenario& s, const Site& site);

}  // namespace hexswarm
