#pragma once
// Importing a RoboCup Rescue city (rcrs-server's maps/<city>/map/map.gml and scenario.xml) as a hex
// scenario: a grid laid over the map, its cells sorted into roads, buildings to search and blocked
// ground, the agents as typed robot groups and the civilians and fires as tasks (docs/rcrs.md has the
// rules). The result is plain data that scenario_text() writes as a scenario file the ordinary reader
// loads.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hexswarm/core/hex.hpp"
#include "hexswarm/io/imported_map.hpp"

namespace hexswarm {

// Where the robots start: where scenario.xml puts the agents, by its refuges, or one of the reader's
// start modes for the whole team (parallel alignment's line, a corner, the centre).
enum class RcrsStart { Agents, Refuges, Line, Corner, Center };

struct RcrsOptions {
  double cell = 10.0;                  // m between neighbouring cell centres
  std::optional<MapWindow> clip;       // only this part of the map; entities outside it are left out
  double floor_area_per_step = 5.0;    // m^2 of floor one robot searches in a grid step
  int road_time = 1;                   // grid steps to explore a road or open cell
  RcrsStart start = RcrsStart::Agents;
  // Civilians as timeless tasks, one per area (civilian_time, rescuers), or buried civilians whose health
  // runs out (the civilians: section), one a cell near their area, each for one ambulance team.
  bool buried_civilians = false;
  int civilian_time = 10;              // grid steps of work per civilian in a building
  int rescuers = 2;                    // at most this many ambulance teams per civilian task
  int fire_time = 30;                  // grid steps to put out a fire
  int fire_crew = 2;                   // fire brigades a fire needs (at most the team's)
  // Fires as timeless tasks (fire_time, fire_crew), or buildings that burn and spread (the fire: section):
  // scenario.xml's fires lit at step 0 and `fire_starts` more drawn from the seed, each for one brigade.
  bool spreading_fires = false;
  int fire_starts = 0;
  // A map's config folder (rcrs-server's maps/<city>/config): the civilians' and fires' parameters from
  // its misc.cfg, resq-fire.cfg and ignition.cfg; empty: the sections' defaults.
  std::string config_dir;
};

struct RcrsImport : ImportedMap {
  // Counts for the report.
  int buildings = 0, roads = 0, spaces = 0;
  int road_cells = 0, building_cells = 0, blocked_cells = 0, dropped_cells = 0;
};

// Reads the map (and the scenario, when `scenario_path` is not empty) and lays the grid over them.
// Throws ImportError.
RcrsImport import_rcrs(const std::string& gml_path, const std::string& scenario_path, const RcrsOptions& options);

}  // namespace hexswarm
