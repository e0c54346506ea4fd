#pragma once
// A sweep file (docs/sweeps.md): a base scenario, axes over any of its keys, strategies, levels and
// paired runs per point. Read and validated as scenarios are: every rejection names the sweep file, line,
// column and key, and every point of the sweep is read as a scenario before anything runs.
#include <cstdint>
#include <string>
#include <vector>

#include "hexswarm/api/registry.hpp"
#include "hexswarm/io/scenario_reader.hpp"

namespace hexswarm {

// One combination of the axes' values: the overrides that make it (the sweep's `set` first, then one
// per axis), the scenario they give, and each axis's value as written (YAML flow style: "[1, 30]"). The
// scenario was checked as read; its runs read it again, in whatever process runs them, site and all.
struct SweepPoint {
  std::vector<Override> overrides;
  std::vector<std::string> axis_values;
  Scenario scenario;
};

struct SweepSpec {
  std::string file;                // the sweep file, as given
  std::string scenario_source;     // the base scenario's path (relative to the working directory), or `file`
  std::string scenario_text;       // the base scenario's YAML
  std::vector<std::string> axes;   // their keys, in the file's order: runs.csv's columns
  std::vector<SweepPoint> points;  // the product of the axes (zipped axes move together), first axis slowest
  std::vector<std::string> strategies;
  std::vector<std::string> levels;
  int runs = 1;     // paired seeds: seed .. seed + runs - 1 of each point's scenario
  std::string out;  // the output directory the file names, or empty
  bool trace = false;  // each run also writes its trace (docs/trace.md)
  // The base scenario's, with the sweep's set as its overrides; and the sweep file's own SHA-256.
  Provenance provenance;
  std::string sweep_sha256;
};

// `levels`: the level names a sweep may choose from (the first is the default).
SweepSpec read_sweep(const std::string& path, const Registry& registry, const std::vector<std::string>& levels);
SweepSpec parse_sweep(const std::string& text, const std::string& path, const Registry& registry,
                      const std::vector<std::string>& levels);

}  // namespace hexswarm
