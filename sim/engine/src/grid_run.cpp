#include "hexswarm/engine/grid_run.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "mission.hpp"

namespace hexswarm {

std::vector<int> explore_times(const Scenario& s, const HexMap& map) {
  std::vector<int> t(static_cast<std::size_t>(map.cell_count()), 0);
  for (CellId c = 0; c < map.cell_count(); ++c) {
    if (map.blocked(c)) continue;
    RandomStream rng(s.seed, "explore_time", static_cast<std::uint64_t>(c));
    const ExploreRange range = s.explore_range(c);
    t[c] = static_cast<int>(rng.uniform_int(range.min, range.max));
  }
  return t;
}

Tick lower_bound(const HexMap& map, const std::vector<int>& times, const std::vector<CellId>& starts) {
  const std::vector<int> dist = PathFinder(map).distances_from(starts);
  long long work = 0;
  Tick far = 0;
  std::vector<char> occupied(static_cast<std::size_t>(map.cell_count()), 0);
  for (CellId c : starts) occupied[c] = 1;
  for (CellId c = 0; c < map.cell_count(); ++c) {
    if (map.blocked(c)) continue;
    work += times[c] + (occupied[c] ? 0 : 1);
    far = std::max(far, dist[c] + times[c]);
  }
  const long long n = static_cast<long long>(starts.size());
  return std::max(static_cast<Tick>((work + n - 1) / n), far);
}

namespace {

// The paper's model: a move to a neighbouring cell takes one tick.
class GridLocomotion final : public Locomotion {
 public:
  explicit GridLocomotion(const std::vector<CellId>& starts)
      : cells_(starts), paths_(starts.size()), next_(starts.size(), 0) {}
  int ticks_per_step() const override { return 1; }
  void start(RobotId r, std::vector<CellId> path) override {
    paths_[r] = std::move(path);
    next_[r] = 0;
  }
  void hold(RobotId r, CellId) override { paths_[r].clear(); }
  void freeze(RobotId r) override { paths_[r].clear(); }
  void advance(Tick) override {
    for (std::size_t r = 0; r < paths_.size(); ++r)
      if (next_[r] < paths_[r].size()) cells_[r] = paths_[r][next_[r]++];
  }
  CellId cell(RobotId r) const override { return cells_[r]; }
  bool arrived(RobotId r) const override { return next_[r] == paths_[r].size(); }

 private:
  std::vector<CellId> cells_;
  std::vector<std::vector<CellId>> paths_;
  std::vector<std::size_t> next_;
};

}  // namespace

RunResult run_grid(const Scenario& scenario, const Site& site, Strategy& strategy, const RunOptions& options) {
  check_site_fits(scenario, site);
  GridLocomotion locomotion(site.starts);
  return run_mission(scenario, site.map, site.starts, strategy, locomotion, options);
}

RunResult run_mission(const Scenario& scenario, const HexMap& map, const std::vector<CellId>& starts,
                      Strategy& strategy, Locomotion& locomotion, const RunOptions& options) {
  return Mission(scenario, map, starts, strategy, locomotion, options).run();
}

}  // namespace hexswarm
