#include "hexswarm/io/sweep_reader.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "hexswarm/core/sha256.hpp"
#include "yaml_reader.hpp"

namespace hexswarm {
namespace {

using reading::Reader;

constexpr int kMaxRuns = 100000;
constexpr long long kMaxAxisValues = 100000;
constexpr std::size_t kMaxPoints = 1000000;

std::vector<SchemaSection> sweep_schema(const Registry& registry, const std::vector<std::string>& levels) {
  OptionSchema top;
  top.section("sweep", "a sweep: a base scenario, axes, strategies, levels and runs");
  OptionSchema sweep;
  sweep
      .structured("scenario", "path|mapping", "required", "",
                  "the base scenario: a file (relative to this one) or inline")
      .structured("axes", "{key.path: [values] | {from, to, step}}", "{}", "scenario keys",
                  "the swept keys, combined as a product")
      .structured("zip", "list of [key, key, ...]", "[]", "axes of equal length", "axes that move together")
      .structured("strategies", "list", "[the scenario's]", join(registry.strategy_names()),
                  "strategies at every point")
      .structured("levels", "list", "[" + levels.front() + "]", join(levels), "levels at every point")
      .integer("runs", 30, 1, kMaxRuns, "paired seeds seed .. seed+runs-1 at every point and for every strategy")
      .structured("set", "{key.path: value}", "{}", "scenario keys", "overrides for every run")
      .text("out", "", "the output directory (default: out/<sweep file stem>)")
      .boolean("trace", false, "also write each run's trace, runs/<job>/trace.jsonl.gz, for hexswarm view");
  OptionSchema range;
  range.real("from", 0, -1e15, 1e15, "the first value").required();
  range.real_upto("to", 0, -1e15, 1e15, "the last value, if a whole number of steps from `from`").required();
  range.real("step", 1, 0, 1e15, "between values, above 0").required();
  return {{"", std::move(top)}, {"sweep", std::move(sweep)}, {"sweep.axes{}", std::move(range)}};
}

std::string flow(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::string where(const std::string& file, const YAML::Node& node) {
  return file + ":" + std::to_string(node.Mark().line + 1) + ":" + std::to_string(node.Mark().column + 1);
}

// A number for an axis value: 12 significant digits, so that 0.1 + 2 * 0.1 is written 0.3.
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

struct Axis {
  std::string key;
  std::vector<Override> values;
  YAML::Node node;
};

// {from, to, step}: from, from + step, ... up to `to`; whole numbers when all three are.
std::vector<Override> range_values(const Reader& rd, const YAML::Node& node, const std::string& key,
                                   const std::string& file) {
  const Options o = rd.section(node, "sweep.axes." + key, "sweep.axes{}");
  const double from = o.real("from"), to = o.real("to"), step = o.real("step");
  if (step <= 0) rd.fail(node["step"], "sweep.axes." + key + ".step", "must be above 0");
  if (to < from) rd.fail(node["to"], "sweep.axes." + key + ".to", "must not be below from");
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > kMaxAxisValues)
    rd.fail(node, "sweep.axes." + key,
            "gives " + number(count) + " values, more than " + std::to_string(kMaxAxisValues));
  long long whole = 0;
  const bool integers =
      YAML::convert<long long>::decode(node["from"], whole) && YAML::convert<long long>::decode(node["step"], whole);
  std::vector<Override> out;
  for (long long k = 0; k < static_cast<long long>(count); ++k) {
    const double v = from + static_cast<double>(k) * step;
    out.push_back(
        {key, integers ? std::to_string(static_cast<long long>(std::llround(v))) : number(v), where(file, node)});
  }
  return out;
}

Axis read_axis(const Reader& rd, const YAML::Node& key_node, const YAML::Node& values, const std::string& file) {
  Axis axis{rd.key_text(key_node, "sweep.axes"), {}, values};
  const std::string path = "sweep.axes." + axis.key;
  if (values.IsMap()) {
    axis.values = range_values(rd, values, axis.key, file);
  } else if (values.IsSequence()) {
    if (values.size() == 0) rd.fail(values, path, "an axis needs at least one value");
    if (values.size() > kMaxAxisValues)
      rd.fail(values, path, "has more than " + std::to_string(kMaxAxisValues) + " values");
    for (const auto& v : values) axis.values.push_back({axis.key, flow(v), where(file, v)});
  } else {
    rd.fail(values, path, "expected a list of values, or {from, to, step}");
  }
  return axis;
}

// Names in a list, each one of `choices` and given once.
std::vector<std::string> names(const Reader& rd, const YAML::Node& node, const std::string& key,
                               const std::vector<std::string>& choices) {
  if (!node.IsSequence() || node.size() == 0)
    rd.fail(node, key, "expected a list of at least one of: " + join(choices));
  std::vector<std::string> out;
  for (const auto& n : node) {
    const std::string name = rd.word(n, key, choices);
    if (std::find(out.begin(), out.end(), name) != out.end()) rd.fail(n, key, "'" + name + "' is named twice");
    out.push_back(name);
  }
  return out;
}

// Two keys of which one lies inside the other (robots and robots.count) would overwrite each other.
bool overlapping(const std::string& a, const std::string& b) {
  return a == b || a.rfind(b + ".", 0) == 0 || b.rfind(a + ".", 0) == 0;
}

std::string point_text(const std::vector<Override>& axis_overrides) {
  std::string out;
  for (const Override& o : axis_overrides) out += (out.empty() ? "" : ", ") + o.path + "=" + o.value;
  return out.empty() ? "the base scenario" : out;
}

// sweep.set: overrides for every run, no two of which overlap.
std::vector<Override> read_set(const Reader& rd, const YAML::Node& sw, const std::string& path) {
  std::vector<Override> set;
  if (const YAML::Node s = sw["set"]) {
    if (!s.IsMap()) rd.fail(s, "sweep.set", "expected a mapping of key.path: value");
    rd.check_unique(s, "sweep.set");
    for (const auto& kv : s) {
      const std::string key = rd.key_text(kv.first, "sweep.set");
      for (const Override& other : set)
        if (overlapping(key, other.path)) rd.fail(kv.first, "sweep.set." + key, "overlaps '" + other.path + "'");
      set.push_back({key, flow(kv.second), where(path, kv.second)});
    }
  }

  return set;
}

// sweep.axes, none overlapping another or sweep.set.
std::vector<Axis> read_axes(const Reader& rd, const YAML::Node& sw, const std::vector<Override>& set,
                            const std::string& path) {
  std::vector<Axis> axes;
  if (const YAML::Node a = sw["axes"]) {
    if (!a.IsMap() && !a.IsNull()) rd.fail(a, "sweep.axes", "expected a mapping of key.path: values");
    if (a.IsMap()) rd.check_unique(a, "sweep.axes");
    for (const auto& kv : a) {
      Axis axis = read_axis(rd, kv.first, kv.second, path);
      for (const Override& s : set)
        if (overlapping(axis.key, s.path))
          rd.fail(kv.first, "sweep.axes." + axis.key, "overlaps '" + s.path + "' of sweep.set");
      for (const Axis& other : axes)
        if (overlapping(axis.key, other.key))
          rd.fail(kv.first, "sweep.axes." + axis.key, "overlaps the axis '" + other.key + "'");
      axes.push_back(std::move(axis));
    }
  }
  return axes;
}

// The axes in groups that move together (sweep.zip; every other axis a group of its own), in the file's
// order of each group's first axis.
std::vector<std::vector<std::size_t>> axis_groups(const Reader& rd, const YAML::Node& sw, const std::vector<Axis>& axes,
                                                  const std::vector<std::string>& axis_names) {
  // group_of[a]: a's group.
  std::vector<std::vector<std::size_t>> groups;
  std::vector<int> group_of(axes.size(), -1);
  if (const YAML::Node z = sw["zip"]) {
    if (!z.IsSequence()) rd.fail(z, "sweep.zip", "expected a list of groups of axes, e.g. [[comm.range, comm.loss]]");
    for (const auto& g : z) {
      if (!g.IsSequence() || g.size() < 2) rd.fail(g, "sweep.zip", "a group zips at least two axes: [a, b]");
      std::vector<std::size_t> group;
      for (const auto& n : g) {
        const std::string name = rd.word(n, "sweep.zip", axis_names);
        const std::size_t i =
            static_cast<std::size_t>(std::find(axis_names.begin(), axis_names.end(), name) - axis_names.begin());
        if (group_of[i] >= 0) rd.fail(n, "sweep.zip", "'" + name + "' is zipped twice");
        group_of[i] = static_cast<int>(groups.size());
        group.push_back(i);
      }
      for (std::size_t i : group)
        if (axes[i].values.size() != axes[group.front()].values.size())
          rd.fail(g, "sweep.zip",
                  "zips axes of different lengths: " + axes[group.front()].key + " has " +
                      std::to_string(axes[group.front()].values.size()) + " values, " + axes[i].key + " has " +
                      std::to_string(axes[i].values.size()));
      groups.push_back(std::move(group));
    }
  }
  std::vector<std::vector<std::size_t>> order;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (group_of[i] < 0)
      order.push_back({i});
    else if (groups[static_cast<std::size_t>(group_of[i])].front() == i)
      order.push_back(groups[static_cast<std::size_t>(group_of[i])]);
  }
  return order;
}

// Every point of the product of the groups, first group slowest, each read as a scenario now so that a
// bad value fails here.
void add_points(const Reader& rd, const YAML::Node& sw, const std::vector<Axis>& axes,
                const std::vector<std::vector<std::size_t>>& order, const std::vector<Override>& set,
                const std::function<YAML::Node()>& base, const Registry& registry, const std::string& path,
                SweepSpec& spec) {
  std::size_t points = 1;
  for (const auto& g : order) {
    points *= axes[g.front()].values.size();
    if (points > kMaxPoints) rd.fail(sw["axes"], "sweep.axes", "more than " + std::to_string(kMaxPoints) + " points");
  }

  std::vector<std::size_t> at(order.size(), 0);
  for (std::size_t p = 0; p < points; ++p) {
    std::vector<Override> chosen(axes.size());
    for (std::size_t g = 0; g < order.size(); ++g)
      for (std::size_t i : order[g]) chosen[i] = axes[i].values[at[g]];
    SweepPoint point;
    point.overrides = set;
    point.overrides.insert(point.overrides.end(), chosen.begin(), chosen.end());
    for (const Override& c : chosen) point.axis_values.push_back(c.value);
    try {
      point.scenario = reading::read_scenario(base(), spec.scenario_source, point.overrides, registry).scenario;
      point.scenario.provenance.sha256 = sha256_hex(spec.scenario_text);
    } catch (const ScenarioError& e) {
      const std::string msg = e.what();
      // An error a value of this file caused names that value; any other is the combination's.
      if (msg.rfind(path + ":", 0) == 0) throw;
      throw ScenarioError(path + ": error: at " + point_text(chosen) + ": " + msg);
    }
    spec.points.push_back(std::move(point));
    for (std::size_t g = order.size(); g-- > 0;) {
      if (++at[g] < axes[order[g].front()].values.size()) break;
      at[g] = 0;
    }
  }
}

}  // namespace

SweepSpec read_sweep(const std::string& path, const Registry& registry, const std::vector<std::string>& levels) {
  return parse_sweep(reading::read_input(path), path, registry, levels);
}

SweepSpec parse_sweep(const std::string& text, const std::string& path, const Registry& registry,
                      const std::vector<std::string>& levels) {
  YAML::Node root = reading::load_yaml(text, path);
  const Reader rd(path, {}, sweep_schema(registry, levels));
  if (!root.IsMap() || !root["sweep"]) rd.fail(root, "sweep", "missing required key 'sweep'");
  rd.section(root, "", "");
  const YAML::Node sw = root["sweep"];
  const Options o = rd.section(sw, "sweep", "sweep");
  SweepSpec spec;
  spec.file = path;
  spec.runs = static_cast<int>(o.integer("runs"));
  spec.out = o.word("out");
  spec.trace = o.boolean("trace");

  // The base scenario: a file beside this one, or inline (then its errors name this file's lines).
  const YAML::Node scn = sw["scenario"];
  if (!scn) rd.fail(sw, "sweep.scenario", "missing required key: a scenario file, or a scenario inline");
  // A fresh tree each time it is read (overrides write into it); YAML::Clone would lose the marks that
  // errors name lines and columns by.
  std::function<YAML::Node()> base;
  if (scn.IsScalar()) {
    spec.scenario_source = (std::filesystem::path(path).parent_path() / scn.Scalar()).lexically_normal().string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(spec.scenario_source, ec))
      rd.fail(scn, "sweep.scenario", "no scenario file " + spec.scenario_source);
    spec.scenario_text = reading::read_input(spec.scenario_source);
    base = [&spec] { return reading::load_yaml(spec.scenario_text, spec.scenario_source); };
  } else if (scn.IsMap()) {
    spec.scenario_source = path;
    YAML::Emitter e;
    e << scn;
    spec.scenario_text = std::string(e.c_str()) + "\n";
    base = [&text] { return YAML::Load(text)["sweep"]["scenario"]; };
  } else {
    rd.fail(scn, "sweep.scenario", "expected a scenario file's path, or a scenario inline");
  }
  const Scenario base_scenario = reading::read_scenario(base(), spec.scenario_source, {}, registry).scenario;

  spec.strategies = sw["strategies"] ? names(rd, sw["strategies"], "sweep.strategies", registry.strategy_names())
                                     : std::vector<std::string>{base_scenario.strategy};
  spec.levels =
      sw["levels"] ? names(rd, sw["levels"], "sweep.levels", levels) : std::vector<std::string>{levels.front()};

  const std::vector<Override> set = read_set(rd, sw, path);
  spec.sweep_sha256 = sha256_hex(text);
  spec.provenance = base_scenario.provenance;
  spec.provenance.sha256 = sha256_hex(spec.scenario_text);
  for (const Override& s : set) spec.provenance.overrides.push_back(s.path + "=" + s.value);
  const std::vector<Axis> axes = read_axes(rd, sw, set, path);
  for (const Axis& a : axes) spec.axes.push_back(a.key);
  add_points(rd, sw, axes, axis_groups(rd, sw, axes, spec.axes), set, base, registry, path, spec);
  return spec;
}

}  // namespace hexswarm
