#include "hexswarm/api/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hexswarm/api/registry.hpp"

namespace hexswarm {

double MotionConfig::step_seconds() const {
  return seconds_per_step > 0 ? seconds_per_step : std::sqrt(3.0) * cell_radius / max_speed;
}

int TaskSpec::size() const {
  int n = 0;
  for (const auto& [type, count] : needs) n += count;
  return n;
}

int Scenario::robot_group(RobotId r) const {
  int g = 0;
  for (; g + 1 < static_cast<int>(groups.size()) && r >= groups[g].count; ++g) r -= groups[g].count;
  return g;
}

int Scenario::robot_count() const {
  int n = 0;
  for (const auto& g : groups) n += g.count;
  return n;
}

namespace {
template <class Info>
Options options_for(const Scenario& s, const Info& info) {
  return info.options.empty() ? Options() : s.options(info.name);
}
}  // namespace

std::unique_ptr<Strategy> make_strategy(const Registry& registry, const Scenario& s, const std::string& name) {
  const StrategyInfo* info = registry.strategy(name);
  if (!info) {
    throw ScenarioError("error: unknown strategy '" + name + "'" + suggestion(name, registry.strategy_names()));
  }
  return info->make(options_for(s, *info));
}

std::unique_ptr<TaskAllocator> make_allocator(const Registry& registry, const Scenario& s) {
  if (s.tasks.empty() && s.random_tasks.count == 0 && !s.civilians.any() && !s.fire.any()) return nullptr;
  const AllocatorInfo* info = registry.allocator(s.task_allocation);
  if (!info) throw ScenarioError(s.source + ": error: task_allocation: unknown allocator '" + s.task_allocation + "'");
  return info->make(options_for(s, *info));
}

const Options& Scenario::options(const std::string& component) const {
  const auto it = components.find(component);
  if (it == components.end()) throw std::logic_error("no options for component '" + component + "'");
  return it->second;
}

ExploreRange Scenario::explore_range(CellId c) const {
  return terrain.empty() ? ExploreRange{explore_min, explore_max} : terrain[c];
}

int Scenario::slowest_explore_time() const {
  int slowest = explore_max;
  if (!terrain.empty()) {
    slowest = 0;
    for (const ExploreRange& r : terrain) slowest = std::max(slowest, r.max);
  }
  return slowest;
}

HexMap build_map(const Scenario& s) {
  HexMap m(s.width, s.height);
  for (const Offset& b : s.blocked) m.set_blocked(m.id(b), true);
  return m;
}

int default_max_ticks(const Scenario& s) {
  // Generous: one robot exploring every cell at the slowest time, walking the whole map between cells.
  const long long cells = static_cast<long long>(s.width) * s.height;
  const long long bound = cells * (s.slowest_explore_time() + s.width + s.height) + 1000;
  return static_cast<int>(std::min<long long>(bound, 2000000000LL));
}

}  // namespace hexswarm
