#pragma once
// `hexswarm import rcrs MAP.gml`: a RoboCup Rescue city as a scenario file (docs/rcrs.md).
#include <CLI/CLI.hpp>
#include <string>

#include "hexswarm/io/rcrs_import.hpp"

namespace hexswarm::app {

struct ImportArgs {
  std::string map;
  std::string scenario;
  std::string out;  // empty: standard output
  std::string name;  // empty: the city's folder name
  RcrsOptions options;
};

// Adds `import` with its `rcrs` subcommand to `app`; returns the subcommand that runs the import.
CLI::App* add_import(CLI::App& app, ImportArgs& args);
// Writes the scenario (to a temporary file renamed into place), having loaded it with the ordinary
// reader; prints what the import noted on stderr. Throws ImportError or ScenarioError.
int run_import(const ImportArgs& a, int argc, char** argv);

}  // namespace hexswarm::app
