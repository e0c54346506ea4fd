#include "rcrs_config.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "hexswarm/io/imported_map.hpp"

namespace hexswarm::rcrs {
namespace {

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

void read_into(const std::filesystem::path& path, std::map<std::string, std::string>& out, int depth) {
  std::ifstream in(path);
  if (!in) throw ImportError(path.string() + ": error: cannot read the config file");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = trimmed(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const std::string where = path.string() + ":" + std::to_string(number);
    if (line.starts_with("!include")) {
      if (depth > 16) throw ImportError(where + ": error: !include nested more than 16 deep (a loop?)");
      read_into(path.parent_path() / trimmed(line.substr(8)), out, depth + 1);
      continue;
    }
    const auto colon = line.find(':');
    if (colon == std::string::npos) throw ImportError(where + ": error: expected 'key: value', got '" + line + "'");
    out[trimmed(line.substr(0, colon))] = trimmed(line.substr(colon + 1));
  }
}

// Each (hexswarm key, rcrs-server key, factor) the file sets: its value as written, or times the factor
// (a unit's change) in six digits.
SectionKeys mapped(const std::string& path, const std::map<std::string, std::string>& config,
                   const std::vector<std::tuple<std::string, std::string, double>>& keys) {
  SectionKeys out;
  for (const auto& [ours, theirs, factor] : keys) {
    const auto it = config.find(theirs);
    if (it == config.end()) continue;
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(it->second, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != it->second.size())
      throw ImportError(path + ": error: " + theirs + ": expected a number, got '" + it->second + "'");
    std::ostringstream value;
    value << v * factor;
    out.emplace_back(ours, factor == 1 ? it->second : value.str());
  }
  return out;
}

}  // namespace

std::map<std::string, std::string> read_config(const std::string& path) {
  std::map<std::string, std::string> out;
  read_into(path, out, 0);
  return out;
}

// A buried civilian's injury is a partly collapsed wooden building's (the keys' wood.partial) and its
// buriedness the range of a wooden building's partial to full collapse.
SectionKeys civilian_keys(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "misc.cfg").string();
  const auto config = read_config(path);
  SectionKeys out = mapped(path, config, {{"min", "misc.buriedness.wood.partial.value", 1}, {"max", "misc.buriedness.wood.all.value", 1}});
  if (out.size() == 2) out = {{"buriedness", "[" + out[0].second + ", " + out[1].second + "]"}};
  else out.clear();
  for (auto& kv : mapped(path, config,
                {{"slight", "misc.injury.bury.wood.partial.slight", 1},
                 {"serious", "misc.injury.bury.wood.partial.serious", 1},
                 {"critical", "misc.injury.bury.wood.partial.critical", 1},
                 {"slight_damage", "misc.injury.bury.slight", 1},
                 {"serious_damage", "misc.injury.bury.serious", 1},
                 {"critical_damage", "misc.injury.bury.critical", 1},
                 {"damage_k", "misc.injury.bury.k", 1},
                 {"damage_l", "misc.injury.bury.l", 1},
                 {"noise_mean", "misc.injury.bury.noise.mean", 1},
                 {"noise_sd", "misc.injury.bury.noise.sd", 1}}))
    out.push_back(std::move(kv));
  return out;
}

SectionKeys fire_keys(const std::string& dir) {
  const std::string fire = (std::filesystem::path(dir) / "resq-fire.cfg").string();
  auto out = mapped(fire, read_config(fire),
                    {{"energy", "resq-fire.wooden_energy", 1},
                     {"capacity", "resq-fire.wooden_capacity", 1},
                     {"ignition_point", "resq-fire.wooden_ignition", 1},
                     {"burn_rate_mean", "resq-fire.burn-rate-average", 1},
                     {"burn_rate_sd", "resq-fire.burn-rate-variance", 1},
                     {"radiation_coefficient", "resq-fire.radiation_coefficient", 1},
                     {"air_to_building_flow", "resq-fire.air_to_building_flow", 1},
                     {"air_to_air_flow", "resq-fire.air_to_air_flow", 1},
                     {"air_cell_heat_capacity", "resq-fire.air_cell_heat_capacity", 1},
                     {"air_cell_size", "resq-fire.cell_size", 0.001},
                     {"energy_loss", "resq-fire.energy_loss", 1},
                     {"max_ray_distance", "resq-fire.max_ray_distance", 0.001},
                     {"water", "resq-fire.max_extinguish_power_sum", 1},
                     {"water_thermal_capacity", "resq-fire.water_thermal_capacity", 1},
                     {"gamma", "resq-fire.gamma", 1}});
  const std::string ignition = (std::filesystem::path(dir) / "ignition.cfg").string();
  for (auto& kv : mapped(ignition, read_config(ignition), {{"ignition_lambda", "ignition.random.lambda", 1}}))
    out.push_back(std::move(kv));
  return out;
}

}  // namespace hexswarm::rcrs
