// `hexswarm import rcrs MAP.gml`: a RoboCup Rescue city as a scenario file (docs/rcrs.md); `hexswarm
// import map FILE`: a ROS occupancy grid, a MovingAI map or an image as one (docs/maps.md).
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "hexswarm/usecases/import.hpp"
#include "verbs.hpp"

namespace hexswarm::app {
namespace {

// The command as typed, for the scenario's comment block.
std::string command_line(const std::vector<std::string>& argv) {
  std::string command = "hexswarm";
  for (std::size_t i = 1; i < argv.size(); ++i) command += " " + argv[i];
  return command;
}

// The comment block's first lines: how the file was made, from which files, and under which licence.
std::vector<std::string> made_by(const usecases::RcrsRequest& a, const std::vector<std::string>& argv) {
  const std::string command = command_line(argv);
  auto file = [](const std::string& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    return std::filesystem::path(path).filename().string() + " (" + path + ", " +
           (ec ? std::string("?") : std::to_string(size)) + " bytes)";
  };
  std::vector<std::string> lines = {
      "A RoboCup Rescue city laid out as hex cells, made by:",
      "  " + command,
      "from the map " + file(a.map) + (a.scenario.empty() ? "" : " and the scenario " + file(a.scenario)) + ".",
      "The RoboCup Rescue maps and scenarios (github.com/roborescue/rcrs-server) are Copyright (c) 2017-2021,",
      "RoboCupRescue, under the BSD 3-Clause License: keep this notice and that licence with copies.",
      "Rules of the import (cells, explore times, agents, tasks): docs/rcrs.md of hexswarm."};
  return lines;
}

int run(const usecases::RcrsRequest& a) {
  const usecases::ImportedCity imported = usecases::import_rcrs_city(registry(), a);
  const RcrsImport& city = imported.city;
  for (const std::string& note : city.notes) std::cerr << "import: " << note << "\n";
  int robots = 0;
  for (const ImportedGroup& g : city.groups) robots += g.count;
  std::cerr << "import: " << city.name << ": " << city.width << " x " << city.height << " cells (" << city.road_cells
            << " road, " << city.building_cells << " building, " << city.blocked_cells << " blocked), " << robots
            << " robots in " << city.groups.size() << " groups, " << city.tasks.size()
            << (city.tasks.size() == 1 ? " task" : " tasks");
  if (!city.civilians.empty()) std::cerr << ", " << city.civilians.size() << " buried civilians";
  if (city.fire)
    std::cerr << ", " << city.fire->starts.size() + static_cast<std::size_t>(city.fire->random_starts) << " fires to start";
  std::cerr << "\n";
  if (a.out.empty())
    std::cout << imported.text;
  else
    std::cerr << "wrote " << a.out << "\n";
  return 0;
}

int run_map(const usecases::MapRequest& a) {
  const usecases::ImportedOccupancy imported = usecases::import_occupancy_map(registry(), a);
  const MapImport& m = imported.map;
  for (const std::string& note : m.notes) std::cerr << "import: " << note << "\n";
  std::cerr << "import: " << m.name << ": " << m.pixel_width << " x " << m.pixel_height << " pixels at "
            << m.resolution << " m, " << m.width << " x " << m.height << " cells (" << m.free_cells << " passable, "
            << m.blocked_cells << " blocked), " << m.obstacles.size() << " obstacle boxes\n";
  if (a.out.empty())
    std::cout << imported.text;
  else
    std::cerr << "wrote " << a.out << "\n";
  return 0;
}

// The map importer's options, beside the city importer's.
CLI::App* add_map(CLI::App* import, usecases::MapRequest& a) {
  CLI::App* map = import->add_subcommand("map", "a ROS occupancy grid, a MovingAI map or an image as a scenario file");
  map->add_option("FILE", a.map, "the map: a ROS map .yaml (beside its image), a MovingAI .map, or a PNG/PGM image")
      ->required();
  const std::map<std::string, MapFormat> formats = {
      {"ros", MapFormat::Ros}, {"movingai", MapFormat::MovingAi}, {"image", MapFormat::Image}};
  map->add_option_function<MapFormat>("--format", [&a](const MapFormat& f) { a.options.format = f; },
                                      "what FILE is (default: .yaml ros, .map movingai, anything else an image)")
      ->transform(CLI::CheckedTransformer(formats).description(""))
      ->type_name("ros|movingai|image");
  map->add_option("--cell", a.options.cell, "metres between neighbouring cell centres")
      ->check(CLI::Range(0.01, 10000.0))
      ->capture_default_str();
  map->add_option("--resolution", a.options.resolution,
                  "metres a pixel stands for: required for an image, 1 for a MovingAI map by default")
      ->check(CLI::Range(1e-6, 1e6));
  map->add_option_function<std::vector<double>>(
         "--clip", [&a](const std::vector<double>& w) { a.options.clip = MapWindow{w[0], w[1], w[2], w[3]}; },
         "only this window of the map, X0,Y0,X1,Y1 in its own metres (y up)")
      ->delimiter(',')
      ->expected(4);
  map->add_option("--free-fraction", a.options.free_fraction, "share of a cell's hexagon that must be free")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  const std::map<std::string, UnknownAs> unknowns = {{"blocked", UnknownAs::Blocked}, {"rubble", UnknownAs::Rubble}};
  map->add_option("--unknown", a.options.unknown,
                  "ROS's unknown pixels: blocked, or free ground with rubble at the motion level")
      ->transform(CLI::CheckedTransformer(unknowns).description(""))
      ->type_name("blocked|rubble")
      ->default_str("blocked");
  const std::map<std::string, SlowTerrain> slows = {
      {"movingai", SlowTerrain::MovingAi}, {"slow", SlowTerrain::Slow}, {"blocked", SlowTerrain::Blocked}};
  map->add_option("--slow-terrain", a.options.slow,
                  "MovingAI's trees, swamp and water: as its benchmarks (trees and water blocked, swamp slow), all "
                  "slow, or all blocked")
      ->transform(CLI::CheckedTransformer(slows).description(""))
      ->type_name("movingai|slow|blocked")
      ->default_str("movingai");
  map->add_option_function<std::vector<int>>(
         "--explore-time",
         [&a](const std::vector<int>& t) {
           if (t[0] < 1 || t[0] > t[1]) throw CLI::ValidationError("--explore-time", "needs 1 <= MIN <= MAX");
           a.options.explore_min = t[0], a.options.explore_max = t[1];
         },
         "grid steps to explore a free cell, MIN,MAX (default 1,30, the paper's)")
      ->delimiter(',')
      ->expected(2);
  map->add_option("--slow-factor", a.options.slow_factor, "how many times as long a slow cell takes to explore")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  map->add_option_function<std::string>(
         "--start",
         [&a](const std::string& s) {
           static const std::map<std::string, MapStart> modes = {{"corner", MapStart::Corner},
                                                                 {"line", MapStart::Line},
                                                                 {"center", MapStart::Center},
                                                                 {"origin", MapStart::Origin}};
           if (const auto it = modes.find(s); it != modes.end()) {
             a.options.start = it->second;
             return;
           }
           std::istringstream in(s);
           char comma = 0;
           if (!(in >> a.options.pixel_col >> comma >> a.options.pixel_row) || comma != ',' || !in.eof())
             throw CLI::ValidationError("--start", "expected corner, line, center, origin or a pixel COL,ROW, not " + s);
           a.options.start = MapStart::Pixel;
         },
         "the team's start: corner, line or center of the map, its origin, or around the pixel COL,ROW (row 0 the "
         "top)")
      ->type_name("corner|line|center|origin|COL,ROW")
      ->default_str("corner");
  map->add_option_function<std::string>(
         "--scen",
         [&a](const std::string& f) {
           a.options.scen = f;
           a.options.start = MapStart::Scen;
         },
         "a MovingAI .scen file: the team starts around its first start")
      ->type_name("FILE.scen");
  map->add_option("--robots", a.options.robots, "robots in the team")->check(CLI::Range(1, 1000000))->capture_default_str();
  map->add_option("--name", a.name, "the scenario's name (default: the file's name without its extension)");
  map->add_option("--out", a.out, "the scenario file to write (default: standard output)")->type_name("FILE.yaml");
  return map;
}

}  // namespace

std::vector<Verb> add_import(CLI::App& app, const std::vector<std::string>& argv) {
  auto request = std::make_shared<usecases::RcrsRequest>();
  usecases::RcrsRequest& a = *request;
  CLI::App* import = app.add_subcommand("import", "make a scenario from another simulator's map");
  import->require_subcommand(1);
  CLI::App* rcrs = import->add_subcommand("rcrs", "a RoboCup Rescue map.gml (and scenario.xml) as a scenario file");
  rcrs->add_option("MAP", a.map, "the city's map.gml")->required();
  rcrs->add_option("--scenario", a.scenario, "its scenario.xml: agents become robots, civilians and fires tasks");
  rcrs->add_option("--cell", a.options.cell, "metres between neighbouring cell centres")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  rcrs->add_option_function<std::vector<double>>(
          "--clip",
          [&a](const std::vector<double>& w) {
            a.options.clip = MapWindow{w[0], w[1], w[2], w[3]};
          },
          "only this window of the map, X0,Y0,X1,Y1 in its own metres (y north)")
      ->delimiter(',')
      ->expected(4);
  rcrs->add_option("--floor-area-per-step", a.options.floor_area_per_step,
                   "m^2 of building floor a robot searches per grid step")
      ->check(CLI::Range(0.01, 1e9))
      ->capture_default_str();
  rcrs->add_option("--road-time", a.options.road_time, "grid steps to explore a road or open cell")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  const std::map<std::string, RcrsStart> starts = {{"agents", RcrsStart::Agents},
                                                   {"refuges", RcrsStart::Refuges},
                                                   {"line", RcrsStart::Line},
                                                   {"corner", RcrsStart::Corner},
                                                   {"center", RcrsStart::Center}};
  rcrs->add_option("--start", a.options.start,
                   "agents (where scenario.xml puts them), refuges (all by the refuges), or the whole team's "
                   "line, corner or center")
      ->transform(CLI::CheckedTransformer(starts).description(""))
      ->type_name("agents|refuges|line|corner|center")
      ->default_str("agents");
  const std::map<std::string, bool> civilians = {{"tasks", false}, {"buried", true}};
  rcrs->add_option("--civilians", a.options.buried_civilians,
                   "tasks (one per area, timeless), or buried (whose health runs out: the civilians: section)")
      ->transform(CLI::CheckedTransformer(civilians).description(""))
      ->type_name("tasks|buried")
      ->default_str("tasks");
  rcrs->add_option("--civilian-time", a.options.civilian_time, "grid steps of work per civilian")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  rcrs->add_option("--rescuers", a.options.rescuers, "at most this many ambulance teams per building's civilians")
      ->check(CLI::Range(1, 7))
      ->capture_default_str();
  rcrs->add_option("--fire-time", a.options.fire_time, "grid steps to put out a fire")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  rcrs->add_option("--fire-crew", a.options.fire_crew, "fire brigades a fire needs")
      ->check(CLI::Range(1, 7))
      ->capture_default_str();
  const std::map<std::string, bool> fires = {{"tasks", false}, {"spread", true}};
  rcrs->add_option("--fires", a.options.spreading_fires,
                   "tasks (one per building, timeless), or spread (buildings that burn: the fire: section)")
      ->transform(CLI::CheckedTransformer(fires).description(""))
      ->type_name("tasks|spread")
      ->default_str("tasks");
  rcrs->add_option("--fire-starts", a.options.fire_starts,
                   "with --fires spread: buildings more set alight at step 0, drawn from the scenario's seed")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  rcrs->add_option("--config", a.options.config_dir,
                   "the map's config folder (maps/<city>/config): civilians' and fires' parameters from its "
                   "misc.cfg, resq-fire.cfg and ignition.cfg")
      ->type_name("DIR");
  rcrs->add_option("--name", a.name, "the scenario's name (default: the city's folder, maps/<city>/map/map.gml)");
  rcrs->add_option("--out", a.out, "the scenario file to write (default: standard output)")->type_name("FILE.yaml");
  auto map_request = std::make_shared<usecases::MapRequest>();
  CLI::App* map = add_map(import, *map_request);
  return {{rcrs,
           [request, argv] {
             request->made_by = made_by(*request, argv);
             return run(*request);
           }},
          {map, [map_request, argv] {
             map_request->made_by = {"A map laid out as hex cells, made by:", "  " + command_line(argv)};
             return run_map(*map_request);
           }}};
}

}  // namespace hexswarm::app
