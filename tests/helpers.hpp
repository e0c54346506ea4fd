#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hexswarm/behaviors/components.hpp"
#include "hexswarm/engine/grid_run.hpp"
#include "hexswarm/engine/motion_run.hpp"
#include "hexswarm/io/report.hpp"
#include "hexswarm/io/scenario_reader.hpp"
#include "hexswarm/radio/knowledge.hpp"

namespace hexswarm::testing {

inline const Registry& components() { return shipped_components(); }

inline Scenario scenario_from(const std::string& yaml, const std::vector<Override>& overrides = {}) {
  return parse_scenario(yaml, "test.yaml", overrides, components()).scenario;
}

inline Scenario shipped(const std::string& name, const std::vector<Override>& overrides = {}) {
  return load_scenario(std::string(HEXSWARM_SOURCE_DIR) + "/scenarios/" + name, overrides, components()).scenario;
}

// Sensors a test sets by hand: what a strategy sees besides its belief.
class FakeSensors final : public Sensors {
 public:
  bool alarm = false;
  bool taken = false;
  bool cell_taken_by_other(RobotId) const override { return taken; }
  bool departure_alarm(RobotId, CellId) const override { return alarm; }
};

inline std::vector<CellId> passable_cells(const HexMap& map) {
  std::vector<CellId> out;
  for (CellId c = 0; c < map.cell_count(); ++c)
    if (map.passable(c)) out.push_back(c);
  return out;
}

// An empty scratch path of this process's own, so that suites running at once never share files.
inline std::filesystem::path scratch(const std::string& name) {
  const auto p = std::filesystem::path(::testing::TempDir()) / ("hexswarm_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p;
}

// A scratch file (see scratch) holding `bytes`.
inline std::filesystem::path scratch_file(const std::string& name, const std::string& bytes) {
  const std::filesystem::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int code;  // the exit code; -1 when killed by a signal
  std::string out;
  std::string err;
};

// The hexswarm binary run through the shell with `args`, as a user types them.
inline Outcome hexswarm_cli(const std::string& args) {
  const auto out = scratch("cli_stdout.txt"), err = scratch("cli_stderr.txt");
  const int status =
      std::system((std::string(HEXSWARM_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string()).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// A grid run on the scenario's site, built afresh (tests change scenarios after reading them); the
// scenario's tasks, if any, get the allocator the command line would give them.
inline RunResult run(const Scenario& s, const std::string& strategy, RunOptions options = {}) {
  auto st = make_strategy(components(), s, strategy);
  const auto allocator = make_allocator(components(), s);
  if (!options.allocator) options.allocator = allocator.get();
  return run_grid(s, make_site(s), *st, options);
}

// The same at the motion level, with the scenario's pilot.
inline RunResult run_motion(const Scenario& s, const std::string& strategy, RunOptions options = {}) {
  auto st = make_strategy(components(), s, strategy);
  auto pilot = components().pilot(s.motion.avoidance)->make(pilot_params(s.motion));
  const auto allocator = make_allocator(components(), s);
  if (!options.allocator) options.allocator = allocator.get();
  return hexswarm::run_motion(s, make_site(s), *st, *pilot, options);
}

// summary.json without its profile (wall times, which differ from run to run) and its provenance (which
// names the build): what must be identical for the same scenario and seed.
inline std::string results_json(const RunResult& r) {
  auto j = nlohmann::ordered_json::parse(summary_json(r));
  j.erase("profile");
  j.erase("provenance");
  return j.dump();
}

// summary.json, parsed.
inline nlohmann::ordered_json summary(const RunResult& r) { return nlohmann::ordered_json::parse(summary_json(r)); }

// What an allocator is given, for robots standing still on `cells`: a topology of range 1, beliefs that
// have heard everyone in range, and a lossless courier.
class AllocationRig {
 public:
  AllocationRig(const HexMap& map, std::vector<CellId> cells, std::vector<std::string> types)
      : map_(map),
        cells_(std::move(cells)),
        types_(std::move(types)),
        alive_(cells_.size(), 1),
        topology_(map_),
        knowledge_(make_knowledge(CommConfig{}, map_.cell_count(), static_cast<int>(cells_.size()), 1)),
        courier_(CommConfig{}, 1) {
    topology_.rebuild(cells_, 1);
    std::vector<TableEntry> selves;
    for (CellId c : cells_) selves.push_back(TableEntry{c, kNoCell, 0, 0, Activity::Idle, Period::Exploring, true});
    knowledge_->exchange(0, topology_, selves);
  }
  TaskView view(Tick now, const std::vector<Task>& tasks) {
    return {now, 1, map_, tasks, cells_, alive_, types_, topology_, *knowledge_, courier_, 0, 1};
  }

 private:
  const HexMap& map_;
  std::vector<CellId> cells_;
  std::vector<std::string> types_;
  std::vector<char> alive_;
  Topology topology_;
  std::unique_ptr<Knowledge> knowledge_;
  Courier courier_;
};

}  // namespace hexswarm::testing
