#include "hexswarm/engine/fire.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hexswarm/core/metric_layout.hpp"

namespace hexswarm {
namespace {
constexpr double kStefanBoltzmann = 0.000000056704;  // as resq-fire's Building has it
constexpr double kAmbientKelvin = 293;               // resq-fire's radiation assumes this ambient
constexpr double kFloorHeight = 3;                   // m (resq-fire's Building.FLOOR_HEIGHT)
constexpr double kRayStep = 0.1;                     // cells between the points a ray looks at
// resq-fire's score of a building by its fieryness (score.cfg's building-fire weights).
constexpr double kScoreWeight[] = {1.0, 0.66, 0.33, 0.0, 0.90, 0.75, 0.5, 0.25, 0.0};
}  // namespace

Fire::Fire(const Scenario& sc, const HexMap& map)
    : config_(sc.fire),
      map_(map),
      index_(static_cast<std::size_t>(map.cell_count()), -1),
      air_(static_cast<std::size_t>(map.cell_count()), 0.0),
      burn_rate_(sc.seed, "fire"),
      ignition_(sc.seed, "ignition") {
  const double cell_area = std::sqrt(3.0) / 2.0 * config_.cell_size * config_.cell_size;
  const double samples = cell_area / (config_.air_cell_size * config_.air_cell_size);
  const double sample_mm = config_.air_cell_size * 1000;  // resq-fire's SAMPLE_SIZE is in mm
  sample_capacity_ = samples * config_.air_cell_heat_capacity * sample_mm;
  // A building of floor area `floor` over `cells`, its outline `walls` m long (0: a hexagon's of its
  // ground, a floor at most the cells' area).
  auto add = [&](std::vector<CellId> cells, double floor, double walls) {
    Building b;
    b.floor = floor;
    const double volume = floor * kFloorHeight;
    b.capacity = volume * config_.capacity;
    b.initial_fuel = b.fuel = volume * config_.energy;
    const double ground = std::min(floor, cell_area * static_cast<double>(cells.size()));
    const double side = std::sqrt(2.0 * ground / (3.0 * std::sqrt(3.0)));
    b.wall_area = (walls > 0 ? walls : 6 * side) * kFloorHeight;
    // Its air samples, spread evenly over its cells' air.
    b.air_share = config_.air_to_building_flow * (ground / static_cast<double>(cells.size()) /
                                                  (config_.air_cell_size * config_.air_cell_size)) * sample_mm;
    for (const CellId c : cells) index_[c] = static_cast<int>(buildings_.size());
    b.cells = std::move(cells);
    buildings_.push_back(std::move(b));
  };
  if (!config_.whole_buildings.empty()) {
    for (const FireConfig::Building& w : config_.whole_buildings) {
      std::vector<CellId> cells;
      for (const Offset& o : w.cells) cells.push_back(map.id(o));
      std::sort(cells.begin(), cells.end());
      add(std::move(cells), w.floor, w.walls);
    }
  } else {
    for (CellId c = 0; c < map.cell_count(); ++c) {
      const double floor = config_.floor_area.empty() ? cell_area : config_.floor_area[c];
      if (map.passable(c) && floor > 0) add({c}, floor, 0);
    }
  }
  cast_rays();
  // Every cell's neighbours, once: the air's spread reads them every step.
  std::array<CellId, 6> around{};
  around_begin_.push_back(0);
  for (CellId c = 0; c < map.cell_count(); ++c) {
    const int n = map.neighbours(c, around);
    around_.insert(around_.end(), around.begin(), around.begin() + n);
    around_begin_.push_back(around_.size());
  }
  std::vector<int> starts;
  for (const Offset& o : config_.starts) starts.push_back(index_[map.id(o)]);
  RandomStream pick(sc.seed, "fire_starts");
  std::vector<int> unlit;
  for (int i = 0; i < static_cast<int>(buildings_.size()); ++i)
    if (std::find(starts.begin(), starts.end(), i) == starts.end()) unlit.push_back(i);
  for (int k = 0; k < config_.random_starts && !unlit.empty(); ++k) {
    const auto at = static_cast<std::size_t>(pick.uniform_int(0, static_cast<std::int64_t>(unlit.size()) - 1));
    starts.push_back(unlit[at]);
    unlit.erase(unlit.begin() + static_cast<std::ptrdiff_t>(at));
  }
  for (const int i : starts) ignite(buildings_[i]);
  count();
}

void Fire::count() {
  int burnt_out = 0;
  for (const Building& b : buildings_) burnt_out += b.fuel <= 0;
  by_step_.emplace_back(burning(), burnt_out);
}

std::vector<CellId> Fire::burning_cells() const {
  std::vector<CellId> out;
  for (const Building& b : buildings_)
    if (burns(b)) out.push_back(b.cells.front());
  return out;
}

// resq-fire casts rays from every wall and counts which building each hits first; a building takes the
// share of the rays it caught of the heat radiated. Here `rays` rays leave each of its cells' centres
// evenly spread (half a spacing off the cells' corners) and go through cells of no other building, up to
// max_ray_distance, or off the map, where they are lost.
void Fire::cast_rays() {
  const MetricLayout layout(1.0 / std::sqrt(3.0));  // centres one unit apart: distances in cells
  const double reach = config_.max_ray_distance / config_.cell_size;
  for (int self = 0; self < static_cast<int>(buildings_.size()); ++self) {
    Building& b = buildings_[self];
    std::vector<int> hits;
    for (const CellId cell : b.cells) {
      const Eigen::Vector2d from = layout.centre(map_.offset(cell));
      for (int k = 0; k < config_.rays; ++k) {
        const double angle = 2.0 * std::numbers::pi * (k + 0.5) / config_.rays;
        const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
        for (double d = kRayStep; d <= reach; d += kRayStep) {
          const Offset at = layout.cell_at(from + d * dir);
          if (!map_.contains(at)) break;
          const int hit = index_[map_.id(at)];
          if (hit < 0 || hit == self) continue;
          hits.push_back(hit);
          break;
        }
      }
    }
    const double rays = static_cast<double>(config_.rays) * static_cast<double>(b.cells.size());
    std::sort(hits.begin(), hits.end());
    for (std::size_t i = 0; i < hits.size();) {
      std::size_t j = i;
      while (j < hits.size() && hits[j] == hits[i]) ++j;
      b.links.push_back({hits[i], static_cast<double>(j - i) / rays});
      i = j;
    }
  }
}

void Fire::pour(CellId cell, double water) {
  Building& b = buildings_[index_[cell]];
  b.water += water;
  b.watered = b.watered || water > 0;
}

// resq-fire's Simulator.waterCooling: the water takes heat, at most all the building has, and is used up
// in proportion.
void Fire::cool(Building& b) const {
  if (b.water <= 0) return;
  const double coefficient = on_fire(fieryness(b)) ? config_.water_thermal_capacity
                                                   : config_.water_thermal_capacity * config_.gamma;
  const double heat = b.temperature() * b.capacity;
  if (heat <= 0) return;
  double effect = b.water * coefficient, used = b.water;
  if (effect > heat) {
    const double part = 1 - (effect - heat) / effect;
    effect *= part;
    used *= part;
  }
  b.water -= used;
  b.energy -= effect;
}

// resq-fire's Simulator.updateGrid: each air cell takes the mean of its neighbours (cells off the map
// count as cold air), then keeps energy_loss of it.
void Fire::spread_air() {
  std::vector<double> next(air_.size());
  for (CellId c = 0; c < map_.cell_count(); ++c) {
    double sum = 0;
    for (std::size_t k = around_begin_[c]; k < around_begin_[c + 1]; ++k) sum += air_[around_[k]];
    const double mean = sum / 6;
    next[c] = std::max(0.0, (air_[c] + (mean - air_[c]) * config_.air_to_air_flow) * config_.energy_loss);
  }
  air_ = std::move(next);
}

void Fire::step(std::vector<CellId>& lit) {
  std::vector<char> was(buildings_.size());
  for (std::size_t i = 0; i < buildings_.size(); ++i) was[i] = burns(buildings_[i]);
  for (int k = ignition_.poisson(config_.ignition_lambda); k > 0 && !buildings_.empty(); --k)
    ignite(buildings_[static_cast<std::size_t>(ignition_.uniform_int(0, static_cast<std::int64_t>(buildings_.size()) - 1))]);
  for (Building& b : buildings_) cool(b);
  // Burning (Simulator.burn, Building.getConsum): a share of the initial fuel that grows with the heat
  // and the fuel left, at least half a percent.
  for (Building& b : buildings_) {
    if (!burns(b)) continue;
    const double rate = burn_rate_.normal(config_.burn_rate_mean, config_.burn_rate_sd);
    const double share = std::max(0.005, b.temperature() / 1000 * (b.fuel / b.initial_fuel) * rate);
    const double consumed = std::min(b.fuel, b.initial_fuel * share);
    b.energy += consumed;
    b.fuel -= consumed;
  }
  for (Building& b : buildings_) cool(b);
  spread_air();
  // Simulator.exchangeBuilding: each building with its cell's air, then radiation, all emitted from the
  // energies as they stand before anyone receives.
  for (Building& b : buildings_) {
    const double t = b.temperature();
    double gained = 0;
    for (const CellId c : b.cells) {
      const double transfer = (air_[c] - t) * b.air_share;
      air_[c] -= transfer / sample_capacity_;
      gained += transfer;
    }
    b.energy += gained;
  }
  std::vector<double> radiated(buildings_.size());
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    const Building& b = buildings_[i];
    const double t = b.temperature() + kAmbientKelvin;
    radiated[i] = std::min(b.energy, t * t * t * t * b.wall_area * config_.radiation_coefficient * kStefanBoltzmann);
  }
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    for (const Link& l : buildings_[i].links) buildings_[l.to].energy += radiated[i] * l.share;
    buildings_[i].energy -= radiated[i];
  }
  for (Building& b : buildings_) cool(b);
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    Building& b = buildings_[i];
    if (was[i] && !burns(b) && b.watered && b.fuel > 0) b.put_out = true;
    if (was[i] || !burns(b)) continue;
    lit.push_back(b.cells.front());
    b.reignited = b.reignited || b.put_out;
  }
  count();
}

Fieryness Fire::fieryness(const Building& b) const {
  const double left = b.fuel / b.initial_fuel;
  if (burns(b)) return left >= 0.66 ? Fieryness::Heating : left >= 0.33 ? Fieryness::Burning : Fieryness::Inferno;
  if (b.fuel == b.initial_fuel) return b.watered ? Fieryness::WaterDamage : Fieryness::Unburnt;
  if (left >= 0.66) return Fieryness::MinorDamage;
  if (left >= 0.33) return Fieryness::ModerateDamage;
  if (b.fuel > 0) return Fieryness::SevereDamage;
  return Fieryness::BurntOut;
}

Fieryness Fire::fieryness(CellId c) const {
  return index_[c] < 0 ? Fieryness::Unburnt : fieryness(buildings_[index_[c]]);
}

double Fire::fuel_left(CellId c) const {
  return index_[c] < 0 ? 1.0 : buildings_[index_[c]].fuel / buildings_[index_[c]].initial_fuel;
}

double Fire::temperature(CellId c) const { return index_[c] < 0 ? air_[c] : buildings_[index_[c]].temperature(); }

int Fire::burning() const {
  return static_cast<int>(std::count_if(buildings_.begin(), buildings_.end(), [&](const Building& b) { return burns(b); }));
}

// rcrs-server's building damage score (not absolute): the buildings' floor area weighted by fieryness,
// over all their floor area.
BuildingResult Fire::result() const {
  BuildingResult out;
  out.total = static_cast<int>(buildings_.size());
  double weighted = 0, floor = 0;
  for (const Building& b : buildings_) {
    const Fieryness f = fieryness(b);
    if (f == Fieryness::Unburnt || f == Fieryness::WaterDamage)
      ++out.unburnt;
    else if (on_fire(f))
      ++out.burning;
    else if (f == Fieryness::BurntOut)
      ++out.burnt_out;
    else
      ++out.extinguished;
    out.reignited += b.reignited;
    weighted += b.floor * kScoreWeight[static_cast<int>(f)];
    floor += b.floor;
  }
  out.score = floor > 0 ? weighted / floor : 1.0;
  out.by_step = by_step_;
  return out;
}

}  // namespace hexswarm
