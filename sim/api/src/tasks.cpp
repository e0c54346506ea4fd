#include "hexswarm/api/tasks.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "hexswarm/core/rng.hpp"

namespace hexswarm {

int Task::size() const {
  int n = 0;
  for (const auto& [type, count] : needs) n += count;
  return n;
}

int Task::needs_of(const std::string& type) const {
  for (const auto& [t, count] : needs)
    if (t == type) return count;
  return 0;
}

TaskRank task_rank(const std::string& word) { return word == "urgency" ? TaskRank::Urgency : TaskRank::Found; }

OptionSchema task_rank_schema() {
  OptionSchema s;
  s.choice("rank", "found", {"found", "urgency"},
           "which task claims robots first: the earliest found; or the most urgent, by the deadline its finder "
           "judged from a civilian's hit points and damage");
  return s;
}

std::pair<Tick, Tick> rank_key(const Task& t, TaskRank rank) {
  if (rank == TaskRank::Found) return {0, t.found_at};
  return {t.judged_deadline >= 0 ? t.judged_deadline : std::numeric_limits<Tick>::max(), t.found_at};
}

int site_size(const HexMap& map, CellId cell) {
  std::array<CellId, 6> nb{};
  const int k = map.neighbours(cell, nb);
  return 1 + static_cast<int>(std::count_if(nb.begin(), nb.begin() + k, [&](CellId c) { return map.passable(c); }));
}

Task make_task(const HexMap& map, CellId cell, std::vector<std::pair<std::string, int>> needs, int duration,
               int appears) {
  Task t;
  t.cell = cell;
  t.site.push_back(cell);
  std::array<CellId, 6> nb{};
  const int k = map.neighbours(cell, nb);
  for (int i = 0; i < k; ++i)
    if (map.passable(nb[i])) t.site.push_back(nb[i]);
  t.needs = std::move(needs);
  t.duration = duration;
  t.appears = appears;
  return t;
}

std::vector<Task> make_tasks(const Scenario& s, const HexMap& map) {
  std::vector<Task> out;
  std::vector<char> taken(static_cast<std::size_t>(map.cell_count()), 0);
  for (const TaskSpec& spec : s.tasks) {
    out.push_back(make_task(map, map.id(spec.cell), spec.needs, spec.duration, spec.appears));
    taken[map.id(spec.cell)] = 1;
  }
  if (s.civilians.enabled)
    for (const Offset& o : s.civilians.cells) taken[map.id(o)] = 1;
  RandomStream rng(s.seed, "tasks"), appearances(s.seed, "task_appearances");
  std::vector<CellId> free;
  for (CellId c = 0; c < map.cell_count(); ++c)
    if (map.passable(c) && !taken[c]) free.push_back(c);
  for (int i = 0; i < s.random_tasks.count && !free.empty();) {
    const auto pick = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(free.size()) - 1));
    const CellId c = free[pick];
    free.erase(free.begin() + static_cast<std::ptrdiff_t>(pick));
    Task t = make_task(map, c, s.random_tasks.needs, 1);
    if (static_cast<int>(t.site.size()) < t.size()) continue;  // too close to walls for its crew: draw again
    t.duration = static_cast<int>(rng.uniform_int(s.random_tasks.duration_min, s.random_tasks.duration_max));
    t.appears = static_cast<int>(appearances.uniform_int(s.random_tasks.appears_min, s.random_tasks.appears_max));
    out.push_back(std::move(t));
    ++i;
  }
  return out;
}

}  // namespace hexswarm
