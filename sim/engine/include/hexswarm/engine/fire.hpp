#pragma once
// Buildings that burn: rcrs-server's resq-fire reconstructed on the hex map, as
// docs/rcrs.md describes it. Each building cell holds fuel, heat and water; each cell of the map holds
// air. A grid step runs resq-fire's Simulator.step in its order: fires due to start, the water poured,
// burning, the air's spread and loss, the heat the buildings trade with their air and radiate to the
// buildings their rays reach, the water again. What resq-fire draws from a building's walls (wall area,
// rays, air samples) comes here from a hexagon of the building's floor area about the cell's centre.
#include <vector>

#include "hexswarm/api/scenario.hpp"
#include "hexswarm/core/hex.hpp"
#include "hexswarm/core/rng.hpp"
#include "hexswarm/engine/run_result.hpp"

namespace hexswarm {

// rcrs-server's fieryness, in its order: burning while its temperature is at its ignition point and
// fuel is left (heating, burning, inferno by the fuel left: over 66%, over 33%, more than none), else
// damaged by water and fire by the fuel it lost.
enum class Fieryness : std::uint8_t {
  Unburnt,
  Heating,
  Burning,
  Inferno,
  WaterDamage,
  MinorDamage,
  ModerateDamage,
  SevereDamage,
  BurntOut,
};
inline bool on_fire(Fieryness f) { return f >= Fieryness::Heating && f <= Fieryness::Inferno; }

class Fire {
 public:
  // Builds the buildings (one a cell, or the whole buildings given) and their rays, and lights the fires
  // of step 0: the buildings on `starts`, then `random_starts` drawn (stream "fire_starts") among the others.
  Fire(const Scenario& sc, const HexMap& map);
  std::vector<CellId> burning_cells() const;

  // A grid step ends: the thermal update, the step's ignitions lit first. Appends to `lit` the task cells
  // (cell_of) of the buildings that burn now and did not before.
  void step(std::vector<CellId>& lit);
  // Water a crew sprays on `cell` during the coming step; it cools the building at the next step().
  void pour(CellId cell, double water);

  const FireConfig& config() const { return config_; }
  bool building(CellId c) const { return index_[c] >= 0; }
  Fieryness fieryness(CellId c) const;
  // Share of its fuel left, 1 for a cell that is no building: for frames.
  double fuel_left(CellId c) const;
  int burning() const;
  BuildingResult result() const;

  // Per building, the buildings its rays reach and the share of its rays each takes (resq-fire's
  // connection values), for tests.
  struct Link {
    int to;  // index into buildings_
    double share;
  };
  const std::vector<Link>& links(CellId c) const { return buildings_[index_[c]].links; }
  CellId cell_of(int building) const { return buildings_[building].cells.front(); }
  // The cell where the fire of the building on `c` stands as a task; kNoCell off any building.
  CellId task_cell(CellId c) const { return index_[c] < 0 ? kNoCell : buildings_[index_[c]].cells.front(); }
  double temperature(CellId c) const;
  double air_temperature(CellId c) const { return air_[c]; }

 private:
  struct Building {
    std::vector<CellId> cells;  // in id order; the first is where its fire's task stands
    double floor;     // m^2
    double capacity;  // heat capacity: volume * capacity per m^3
    double initial_fuel;
    double fuel;
    double energy = 0;
    double water = 0;
    bool watered = false;
    bool put_out = false;    // it burnt, and water put it out
    bool reignited = false;  // and it burnt again
    double wall_area;  // m^2
    double air_share;  // per cell: what resq-fire's air samples under it sum to, cover * samples * sample size
    std::vector<Link> links;
    double temperature() const { return energy / capacity; }
  };
  void cast_rays();
  void ignite(Building& b) const { b.energy = b.capacity * config_.ignition_point * 1.5; }
  bool burns(const Building& b) const { return b.temperature() >= config_.ignition_point && b.fuel > 0; }
  Fieryness fieryness(const Building& b) const;
  void cool(Building& b) const;
  void spread_air();
  void count();

  FireConfig config_;
  const HexMap& map_;
  std::vector<Building> buildings_;
  std::vector<int> index_;  // per cell: its building, -1 for none
  std::vector<std::pair<int, int>> by_step_;  // burning and burnt out, after each step
  std::vector<double> air_;  // per cell: the air's temperature
  std::vector<CellId> around_;              // the cells' neighbours, cell after cell
  std::vector<std::size_t> around_begin_;   // where each cell's begin in around_
  RandomStream burn_rate_;
  RandomStream ignition_;
  double sample_capacity_;  // heat capacity of the air over one cell
};

}  // namespace hexswarm
