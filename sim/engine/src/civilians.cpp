#include "civilians.hpp"

#include <algorithm>
#include <cmath>

namespace hexswarm {
namespace {
constexpr double kMaxHp = 10000;  // rcrs-server's RSL21ScoreFunction.MAX: a civilian's most hit points
}  // namespace

Civilians::Civilians(const Scenario& sc, const HexMap& map, std::vector<Task>& tasks)
    : config_(sc.civilians), noise_(sc.seed, "civilian_damage") {
  if (!config_.enabled) return;
  std::vector<char> taken(static_cast<std::size_t>(map.cell_count()), 0);
  for (const Task& t : tasks) taken[t.cell] = 1;
  RandomStream rng(sc.seed, "civilians");
  int crew = 0;
  for (const auto& [type, count] : config_.needs) crew += count;
  // The listed cells (the reader checked them), then as many drawn.
  std::vector<CellId> cells;
  for (const Offset& o : config_.cells) {
    cells.push_back(map.id(o));
    taken[map.id(o)] = 1;
  }
  std::vector<CellId> free;
  for (CellId c = 0; c < map.cell_count(); ++c)
    if (map.passable(c) && !taken[c]) free.push_back(c);
  const std::size_t wanted = cells.size() + static_cast<std::size_t>(config_.count);
  for (std::size_t i = 0; civilians_.size() < wanted && (i < cells.size() || !free.empty()); ++i) {
    CellId c = kNoCell;
    if (i < cells.size()) {
      c = cells[i];
    } else {
      const auto pick = static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(free.size()) - 1));
      c = free[pick];
      free.erase(free.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    Task t = make_task(map, c, config_.needs, 1);
    t.kind = TaskKind::Rescue;
    if (static_cast<int>(t.site.size()) < crew) continue;  // too close to walls for its crew: draw again
    const auto buried = rng.uniform_int(config_.buriedness_min, config_.buriedness_max);
    t.duration = static_cast<int>((buried + crew - 1) / crew);  // each robot of the crew digs one unit a step
    // The injury, as rcrs-server draws a bury injury: slight, serious or critical by their chances, the
    // rest none (a civilian without damage never loses hit points).
    const double u = rng.uniform();
    double damage = 0, below = 0;
    for (int kind = 0; kind < 3; ++kind) {
      if (u < below + config_.injury_chance[kind]) {
        damage = config_.injury_damage[kind];
        break;
      }
      below += config_.injury_chance[kind];
    }
    civilians_.push_back({static_cast<int>(tasks.size()), config_.hp, damage});
    tasks.push_back(std::move(t));
  }
}

void Civilians::step(Tick now, std::vector<Task>& tasks) {
  for (Civilian& c : civilians_) {
    Task& task = tasks[c.task];
    if (task.closed() || c.damage <= 0) continue;
    c.damage += config_.damage_k * c.damage * c.damage + config_.damage_l + noise_.normal(config_.noise_mean, config_.noise_sd);
    c.hp = std::max(0, c.hp - static_cast<int>(std::lround(c.damage)));
    if (c.hp == 0) task.expired_at = now;
  }
}

const Civilians::Civilian* Civilians::of_task(int task) const {
  const auto c = std::find_if(civilians_.begin(), civilians_.end(), [&](const Civilian& x) { return x.task == task; });
  return c == civilians_.end() ? nullptr : &*c;
}

Tick Civilians::judged_deadline(int task, Tick now, int ticks_per_step) const {
  const Civilian* c = of_task(task);
  if (c == nullptr || c->damage <= 0) return -1;
  return now + static_cast<Tick>(c->hp / c->damage) * ticks_per_step;
}

float Civilians::health(int task) const {
  const Civilian* c = of_task(task);
  return c == nullptr ? -1.0f : static_cast<float>(c->hp / kMaxHp);
}

CivilianResult Civilians::result(const std::vector<Task>& tasks) const {
  CivilianResult out;
  out.total = static_cast<int>(civilians_.size());
  double hp_sum = 0;
  for (const Civilian& c : civilians_) {
    const Task& task = tasks[c.task];
    out.saved += task.solved_at >= 0;
    out.dead += task.expired_at >= 0;
    hp_sum += c.hp;
  }
  out.hp_sum = hp_sum;
  out.score = score(out.total - out.dead, hp_sum, out.total);
  return out;
}

double Civilians::score(int alive, double hp_sum, int total) {
  if (total == 0) return 0.0;
  return alive * std::exp(-5.0 * (1.0 - hp_sum / (kMaxHp * total)));
}

}  // namespace hexswarm
