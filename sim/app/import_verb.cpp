// `hexswarm import rcrs MAP.gml`: a RoboCup Rescue city as a scenario file (docs/rcrs.md).
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "hexswarm/usecases/import.hpp"
#include "verbs.hpp"

namespace hexswarm::app {
namespace {

// The comment block's first lines: how the file was made, from which files, and under which licence.
std::vector<std::string> made_by(const usecases::RcrsRequest& a, const std::vector<std::string>& argv) {
  std::string command = "hexswarm";
  for (std::size_t i = 1; i < argv.size(); ++i) command += " " + argv[i];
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
            << (city.tasks.size() == 1 ? " task\n" : " tasks\n");
  if (a.out.empty())
    std::cout << imported.text;
  else
    std::cerr << "wrote " << a.out << "\n";
  return 0;
}

}  // namespace

Verb add_import(CLI::App& app, const std::vector<std::string>& argv) {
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
  rcrs->add_option("--name", a.name, "the scenario's name (default: the city's folder, maps/<city>/map/map.gml)");
  rcrs->add_option("--out", a.out, "the scenario file to write (default: standard output)")->type_name("FILE.yaml");
  return {rcrs, [request, argv] {
            request->made_by = made_by(*request, argv);
            return run(*request);
          }};
}

}  // namespace hexswarm::app
