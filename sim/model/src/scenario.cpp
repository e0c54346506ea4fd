#include "hexswarm/sim/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hexswarm/sim/registry.hpp"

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

std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  // Letters' case does not count: GEBEA is gebea, mistyped.
  auto lower = [](std::string text) {
    for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return text;
  };
  const std::string w = lower(word);
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = distance(w, lower(c));
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Accept a suggestion only when fewer than half the letters need changing.
  return best_d * 2 <= std::max<std::size_t>(word.size(), 2) ? best : std::string{};
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates,
                       const std::string& otherwise) {
  const std::string near = nearest_word(word, candidates);
  return near.empty() ? otherwise : "; did you mean '" + near + "'?";
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : separator) + w;
  return out;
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
  if (s.tasks.empty() && s.random_tasks.count == 0) return nullptr;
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
