#include "hexswarm/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace hexswarm {
namespace {

// The keys a scenario may hold, as dotted paths; "robots[]" stands for each item of a robots list.
const std::map<std::string, std::vector<std::string>> kSchema = {
    {"",
     {"name", "seed", "map", "robots", "strategy", "comm", "gebea", "render", "max_ticks", "failures", "tasks",
      "motion", "random_tasks", "task_allocation"}},
    {"map", {"width", "height", "explore_time", "blocked"}},
    {"robots", {"count", "start", "type"}},
    {"robots[]", {"type", "count"}},
    {"comm", {"range", "hop_latency", "loss", "hello_timeout", "share"}},
    {"gebea", {"consult", "consult_patience", "stall", "asterisk_radius"}},
    {"render", {"every", "size", "cell_ids"}},
    {"failures[]", {"robot", "at", "rate"}},
    {"tasks[]", {"cell", "needs", "duration", "appears"}},
    {"random_tasks", {"count", "needs", "duration", "appears"}},
    {"motion",
     {"cell_radius", "robot_radius", "wheel_base", "max_speed", "max_accel", "time_step", "seconds_per_step",
      "decisions_per_step", "sensor_range", "rays", "sense_every", "safety_margin", "avoidance", "rubble_density",
      "rubble"}},
};

// The schema of one item of a list ("tasks[]"), not of a section's mapping.
bool item_schema(const std::string& schema_key) { return !schema_key.empty() && schema_key.back() == ']'; }

// The section (a top-level key) whose mapping allows `key`, for a key written in the wrong place; empty
// when none or several do. Schemas of list items are left out: their keys are not a path.
std::string section_with(const std::string& key) {
  std::string found;
  for (const auto& [section, keys] : kSchema) {
    if (section.empty() || item_schema(section) || std::find(keys.begin(), keys.end(), key) == keys.end()) continue;
    if (!found.empty()) return "";
    found = section;
  }
  return found;
}

class Reader {
 public:
  Reader(std::string source, std::set<std::string> overridden)
      : source_(std::move(source)), overridden_(std::move(overridden)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& msg) const {
    std::ostringstream os;
    // A key an override wrote, or the first key of a path an override created, is the override's fault.
    const bool by_override = std::any_of(overridden_.begin(), overridden_.end(), [&](const std::string& o) {
      return o == key || (!key.empty() && o.rfind(key + ".", 0) == 0) || key.rfind(o + ".", 0) == 0;
    });
    if (by_override) {
      os << "--set " << key << ": error: " << msg;
    } else {
      os << source_;
      if (node.IsDefined() && node.Mark().line >= 0) os << ':' << node.Mark().line + 1 << ':' << node.Mark().column + 1;
      os << ": error: " << (key.empty() ? "" : key + ": ") << msg;
    }
    throw ScenarioError(os.str());
  }

  void check_keys(const YAML::Node& map, const std::string& path, const std::string& schema_key) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping of keys");
    const auto& allowed = kSchema.at(schema_key);
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      const std::string full = path.empty() ? key : path + "." + key;
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string msg = "unknown key '" + key + "'";
        const std::string near = nearest_word(key, allowed);
        // Within a list item a key of some section is more likely a wrong item than a wrong place.
        const std::string elsewhere = near.empty() && !item_schema(schema_key) ? section_with(key) : "";
        if (!near.empty()) msg += "; did you mean '" + near + "'?";
        if (!elsewhere.empty()) msg += "; did you mean '" + elsewhere + "." + key + "'?";
        fail(kv.first, full, msg);
      }
    }
  }

  long long integer(const YAML::Node& n, const std::string& key, long long lo, long long hi) const {
    long long v = 0;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) fail(n, key, "expected an integer");
    if (v < lo || v > hi)
      fail(n, key,
           "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + std::to_string(v));
    return v;
  }

  int integer32(const YAML::Node& n, const std::string& key, int lo, int hi) const {
    return static_cast<int>(integer(n, key, lo, hi));
  }

  double real(const YAML::Node& n, const std::string& key, double lo, double hi_exclusive) const {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(n, key, "expected a number");
    if (!(v >= lo && v < hi_exclusive))
      fail(n, key,
           "must be at least " + shortest(lo) + " and below " + shortest(hi_exclusive) + ", got " + shortest(v));
    return v;
  }

  std::string word(const YAML::Node& n, const std::string& key, const std::vector<std::string>& choices) const {
    if (!n.IsScalar()) fail(n, key, "expected one of: " + join(choices));
    const std::string v = n.as<std::string>();
    if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
    std::string msg = "unknown value '" + v + "'";
    const std::string near = nearest_word(v, choices);
    msg += near.empty() ? "; expected one of: " + join(choices) : "; did you mean '" + near + "'?";
    fail(n, key, msg);
  }

  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a single word or number");
    return n.as<std::string>();
  }

  Offset cell(const YAML::Node& n, const std::string& key, int width, int height) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, key, "expected a cell as [col, row]");
    return {integer32(n[0], key, 0, width - 1), integer32(n[1], key, 0, height - 1)};
  }

  static std::string shortest(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

  static std::string join(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
  }

 private:
  std::string source_;
  std::set<std::string> overridden_;
};

void apply_override(YAML::Node& root, const Override& o) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set " + o.path + ": error: value is not valid YAML: " + e.msg);
  }
  YAML::Node node;
  node.reset(root);
  std::stringstream parts(o.path);
  std::string part;
  std::vector<std::string> keys;
  while (std::getline(parts, part, '.')) keys.push_back(part);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap())
      throw ScenarioError("--set " + o.path + ": error: a key on this path is not a mapping");
    YAML::Node child = node[keys[i]];
    if (!child.IsDefined() || child.IsNull()) {
      node[keys[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[keys[i]];
    }
    node.reset(child);
  }
  if (!node.IsMap()) throw ScenarioError("--set " + o.path + ": error: the parent of this key is not a mapping");
  node[keys.back()] = value;
}

// A site is the task's cell and its six neighbours: at most 7 robots can work on a task.
constexpr int kSiteCells = 7;

std::vector<std::pair<std::string, int>> read_needs(const Reader& rd, const YAML::Node& n, const std::string& key) {
  if (!n || !n.IsMap() || n.size() == 0) rd.fail(n, key, "expected a mapping of robot type to count, e.g. {digger: 2}");
  std::vector<std::pair<std::string, int>> out;
  int total = 0;
  for (const auto& kv : n) {
    out.emplace_back(kv.first.as<std::string>(), rd.integer32(kv.second, key, 1, kSiteCells));
    total += out.back().second;
  }
  if (total > kSiteCells)
    rd.fail(n, key,
            "needs " + std::to_string(total) + " robots, but a site (the cell and its neighbours) holds at most " +
                std::to_string(kSiteCells));
  return out;
}

void read_tasks(const Reader& rd, const YAML::Node& root, Scenario& s, const HexMap& m) {
  if (const YAML::Node t = root["tasks"]) {
    if (!t.IsSequence())
      rd.fail(t, "tasks", "expected a list of {cell: [col, row], needs: {type: count}, duration: N}");
    for (const auto& item : t) {
      rd.check_keys(item, "tasks", "tasks[]");
      if (!item["cell"] || !item["needs"]) rd.fail(item, "tasks", "a task needs cell and needs");
      TaskSpec task;
      task.cell = rd.cell(item["cell"], "tasks.cell", s.width, s.height);
      if (m.blocked(m.id(task.cell))) rd.fail(item["cell"], "tasks.cell", "the task's cell is blocked");
      task.needs = read_needs(rd, item["needs"], "tasks.needs");
      std::array<CellId, 6> nb{};
      const int k = m.neighbours(m.id(task.cell), nb);
      const int site =
          1 + static_cast<int>(std::count_if(nb.begin(), nb.begin() + k, [&](CellId c) { return m.passable(c); }));
      if (task.size() > site)
        rd.fail(item["needs"], "tasks.needs",
                "needs " + std::to_string(task.size()) + " robots, but the site of this cell (the cell and its " +
                    "passable neighbours) holds " + std::to_string(site));
      if (item["duration"]) task.duration = rd.integer32(item["duration"], "tasks.duration", 1, 1000000);
      if (item["appears"]) task.appears = rd.integer32(item["appears"], "tasks.appears", 0, 100000000);
      for (const TaskSpec& other : s.tasks)
        if (other.cell == task.cell) rd.fail(item["cell"], "tasks.cell", "two tasks in one cell");
      s.tasks.push_back(std::move(task));
    }
  }
  if (const YAML::Node r = root["random_tasks"]) {
    rd.check_keys(r, "random_tasks", "random_tasks");
    RandomTasks& g = s.random_tasks;
    if (!r["count"] || !r["needs"]) rd.fail(r, "random_tasks", "needs count and needs");
    g.count = rd.integer32(r["count"], "random_tasks.count", 0, m.passable_count());
    g.needs = read_needs(rd, r["needs"], "random_tasks.needs");
    if (const YAML::Node d = r["duration"]) {
      if (!d.IsSequence() || d.size() != 2) rd.fail(d, "random_tasks.duration", "expected [min, max]");
      g.duration_min = rd.integer32(d[0], "random_tasks.duration", 1, 1000000);
      g.duration_max = rd.integer32(d[1], "random_tasks.duration", g.duration_min, 1000000);
    }
    if (const YAML::Node a = r["appears"]) {
      if (!a.IsSequence() || a.size() != 2) rd.fail(a, "random_tasks.appears", "expected [min, max] in steps");
      g.appears_min = rd.integer32(a[0], "random_tasks.appears", 0, 100000000);
      g.appears_max = rd.integer32(a[1], "random_tasks.appears", g.appears_min, 100000000);
    }
    if (g.count + static_cast<int>(s.tasks.size()) > m.passable_count())
      rd.fail(r["count"], "random_tasks.count", "more tasks than passable cells");
  }
}

void read_motion(const Reader& rd, const YAML::Node& m, Scenario& s) {
  rd.check_keys(m, "motion", "motion");
  MotionConfig& c = s.motion;
  auto metres = [&](const char* key, double& v, double lo, double hi) {
    if (m[key]) v = rd.real(m[key], std::string("motion.") + key, lo, hi);
  };
  metres("cell_radius", c.cell_radius, 0.05, 1000.0);
  metres("robot_radius", c.robot_radius, 0.001, 1000.0);
  metres("wheel_base", c.wheel_base, 0.001, 1000.0);
  metres("max_speed", c.max_speed, 0.001, 1000.0);
  metres("max_accel", c.max_accel, 0.001, 10000.0);
  metres("time_step", c.time_step, 0.001, 1.0);
  metres("seconds_per_step", c.seconds_per_step, 0.0, 1e6);
  metres("sensor_range", c.sensor_range, 0.01, 1000.0);
  metres("safety_margin", c.safety_margin, 0.0, 1000.0);
  metres("rubble_density", c.rubble_density, 0.0, 1.0000001);
  if (m["decisions_per_step"])
    c.decisions_per_step = rd.integer32(m["decisions_per_step"], "motion.decisions_per_step", 1, 1000);
  if (m["rays"]) c.rays = rd.integer32(m["rays"], "motion.rays", 0, 360);
  if (m["sense_every"]) c.sense_every = rd.integer32(m["sense_every"], "motion.sense_every", 1, 1000);
  if (m["avoidance"]) c.avoidance = rd.word(m["avoidance"], "motion.avoidance", {"reactive", "none"}) == "reactive";
  if (const YAML::Node r = m["rubble"]) {
    if (!r.IsSequence()) rd.fail(r, "motion.rubble", "expected a list of [col, row] cells");
    for (const auto& cell : r) s.motion.rubble.push_back(rd.cell(cell, "motion.rubble", s.width, s.height));
  }
  // A robot must fit beside another one inside a cell, or passing and exploring side by side is impossible.
  if (c.robot_radius > 0.25 * c.cell_radius)
    rd.fail(m["robot_radius"] ? m["robot_radius"] : m, "motion.robot_radius",
            "must be at most a quarter of motion.cell_radius so that two robots fit in one cell");
  if (c.sensor_range < 2 * c.robot_radius + c.safety_margin)
    rd.fail(m["sensor_range"] ? m["sensor_range"] : m, "motion.sensor_range",
            "must reach beyond a neighbouring robot's body (2 robot radii plus the safety margin)");
}

}  // namespace

double MotionConfig::step_seconds() const {
  return seconds_per_step > 0 ? seconds_per_step : std::sqrt(3.0) * cell_radius / max_speed;
}

int TaskSpec::size() const {
  int n = 0;
  for (const auto& [type, count] : needs) n += count;
  return n;
}

int Scenario::robot_group(RobotId r) const {
  int g = 0;
  for (; g + 1 < static_cast<int>(groups.size()) && r >= groups[g].count; ++g) r -= groups[g].count;
  return g;
}

int Scenario::robot_count() const {
  int n = 0;
  for (const auto& g : groups) n += g.count;
  return n;
}

Override parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) throw ScenarioError("--set " + arg + ": error: expected key.path=value");
  Override o{arg.substr(0, eq), arg.substr(eq + 1)};
  if (o.path.front() == '.' || o.path.back() == '.' || o.path.find("..") != std::string::npos)
    throw ScenarioError("--set " + o.path + ": error: malformed key path");
  return o;
}

std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Accept a suggestion only when fewer than half the letters need changing.
  return best_d * 2 <= std::max<std::size_t>(word.size(), 2) ? best : std::string{};
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides,
                       const std::vector<std::string>& strategies) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ScenarioError(path + ": error: " + (std::filesystem::exists(path, ec) ? "not a file" : "no such file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": error: cannot open the scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, overrides, strategies);
}

Scenario parse_scenario(const std::string& text, const std::string& source, const std::vector<Override>& overrides,
                        const std::vector<std::string>& strategies) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": error: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  std::set<std::string> overridden;
  for (const auto& o : overrides) {
    apply_override(root, o);
    overridden.insert(o.path);
  }
  Reader rd(source, overridden);
  rd.check_keys(root, "", "");

  Scenario s;
  s.source = source;
  s.name = root["name"] ? rd.text(root["name"], "name") : source;
  if (root["seed"]) s.seed = static_cast<std::uint64_t>(rd.integer(root["seed"], "seed", 0, 1LL << 62));

  if (!root["map"]) rd.fail(root, "map", "missing required key 'map'");
  const YAML::Node map = root["map"];
  rd.check_keys(map, "map", "map");
  if (!map["width"]) rd.fail(map, "map.width", "missing required key");
  if (!map["height"]) rd.fail(map, "map.height", "missing required key");
  s.width = rd.integer32(map["width"], "map.width", 1, 4096);
  s.height = rd.integer32(map["height"], "map.height", 1, 4096);
  if (const YAML::Node et = map["explore_time"]) {
    if (!et.IsSequence() || et.size() != 2) rd.fail(et, "map.explore_time", "expected [min, max]");
    s.explore_min = rd.integer32(et[0], "map.explore_time", 1, 1000000);
    s.explore_max = rd.integer32(et[1], "map.explore_time", s.explore_min, 1000000);
  }
  if (const YAML::Node bl = map["blocked"]) {
    if (!bl.IsSequence()) rd.fail(bl, "map.blocked", "expected a list of [col, row] cells");
    for (const auto& c : bl) s.blocked.push_back(rd.cell(c, "map.blocked", s.width, s.height));
  }

  if (!root["robots"]) rd.fail(root, "robots", "missing required key 'robots'");
  const YAML::Node robots = root["robots"];
  YAML::Node start;
  bool has_start = false;
  auto read_group = [&](const YAML::Node& g, const std::string& schema_key) {
    rd.check_keys(g, "robots", schema_key);
    if (!g["count"]) rd.fail(g, "robots.count", "missing required key");
    s.groups.push_back({g["type"] ? rd.text(g["type"], "robots.type") : "robot",
                        rd.integer32(g["count"], "robots.count", 1, 1000000)});
  };
  if (robots.IsSequence()) {
    for (const auto& g : robots) read_group(g, "robots[]");
    if (s.groups.empty()) rd.fail(robots, "robots", "needs at least one robot group");
  } else {
    read_group(robots, "robots");
    // reset, not operator=: yaml-cpp's = would write into the tree; and reset refuses a missing key.
    has_start = static_cast<bool>(robots["start"]);
    if (has_start) start.reset(robots["start"]);
  }
  const HexMap m = build_map(s);
  if (has_start && start.IsSequence()) {
    s.start = StartMode::Cells;
    for (const auto& c : start) {
      const Offset o = rd.cell(c, "robots.start", s.width, s.height);
      if (m.blocked(m.id(o))) rd.fail(c, "robots.start", "start cell is blocked");
      s.start_cells.push_back(o);
    }
    if (static_cast<int>(s.start_cells.size()) != s.robot_count())
      rd.fail(start, "robots.start",
              "lists " + std::to_string(s.start_cells.size()) + " cells for " + std::to_string(s.robot_count()) +
                  " robots");
  } else if (has_start) {
    const std::string w = rd.word(start, "robots.start", {"line", "corner", "center"});
    s.start = w == "line" ? StartMode::Line : w == "center" ? StartMode::Center : StartMode::Corner;
  }
  if (s.robot_count() > m.passable_count())
    rd.fail(robots, "robots.count",
            std::to_string(s.robot_count()) + " robots do not fit on " + std::to_string(m.passable_count()) +
                " passable cells");

  if (root["strategy"]) s.strategy = rd.word(root["strategy"], "strategy", strategies);
  if (root["task_allocation"])
    s.task_allocation = rd.word(root["task_allocation"], "task_allocation", task_allocation_names());

  if (const YAML::Node comm = root["comm"]) {
    rd.check_keys(comm, "comm", "comm");
    if (comm["range"]) s.comm.range = rd.integer32(comm["range"], "comm.range", 1, 64);
    if (comm["hop_latency"]) s.comm.hop_latency = rd.integer32(comm["hop_latency"], "comm.hop_latency", 0, 1000);
    if (comm["loss"]) s.comm.loss = rd.real(comm["loss"], "comm.loss", 0.0, 1.0);
    if (comm["hello_timeout"])
      s.comm.hello_timeout = rd.integer32(comm["hello_timeout"], "comm.hello_timeout", 1, 1000000);
    if (comm["share"])
      s.comm.share =
          rd.word(comm["share"], "comm.share", {"network", "global"}) == "global" ? Share::Global : Share::Network;
  }
  if (const YAML::Node g = root["gebea"]) {
    rd.check_keys(g, "gebea", "gebea");
    if (g["consult"]) {
      const std::string c = rd.word(g["consult"], "gebea.consult", {"off", "alarm", "alarm_at_target"});
      s.gebea.consult = c == "off" ? Consult::Off : c == "alarm" ? Consult::Alarm : Consult::AlarmAtTarget;
    }
    if (g["stall"])
      s.gebea.stall =
          rd.word(g["stall"], "gebea.stall", {"frontier", "regroup"}) == "regroup" ? Stall::Regroup : Stall::Frontier;
    if (g["asterisk_radius"])
      s.gebea.asterisk_radius = rd.integer32(g["asterisk_radius"], "gebea.asterisk_radius", 1, 100000);
    if (g["consult_patience"])
      s.gebea.consult_patience = rd.integer32(g["consult_patience"], "gebea.consult_patience", 0, 1000000);
  }
  if (const YAML::Node r = root["render"]) {
    rd.check_keys(r, "render", "render");
    if (r["cell_ids"]) {
      bool v = false;
      if (!r["cell_ids"].IsScalar() || !YAML::convert<bool>::decode(r["cell_ids"], v))
        rd.fail(r["cell_ids"], "render.cell_ids", "expected true or false");
      s.render.cell_ids = v;
    }
    if (r["every"]) s.render.every = rd.integer32(r["every"], "render.every", 1, 1000000000);
    if (const YAML::Node size = r["size"]) {
      if (!size.IsSequence() || size.size() != 2) rd.fail(size, "render.size", "expected [width, height] in pixels");
      s.render.width = rd.integer32(size[0], "render.size", 64, 8192);
      s.render.height = rd.integer32(size[1], "render.size", 64, 8192);
    }
  }
  if (const YAML::Node f = root["failures"]) {
    // A list of {robot, at} (scheduled) and at most one {rate} (random), e.g. [{robot: 3, at: 120}, {rate: 0.001}].
    if (!f.IsSequence()) rd.fail(f, "failures", "expected a list of {robot: ID, at: TICK} and {rate: P}");
    bool has_rate = false;
    for (const auto& item : f) {
      rd.check_keys(item, "failures", "failures[]");
      if (item["rate"]) {
        if (has_rate || item["robot"] || item["at"]) rd.fail(item, "failures.rate", "give one {rate: P} on its own");
        s.failures.rate = rd.real(item["rate"], "failures.rate", 0.0, 1.0);
        has_rate = true;
        continue;
      }
      if (!item["robot"] || !item["at"]) rd.fail(item, "failures", "a scheduled failure needs robot and at");
      s.failures.scheduled.push_back({rd.integer32(item["robot"], "failures.robot", 0, s.robot_count() - 1),
                                      rd.integer32(item["at"], "failures.at", 0, 2000000000)});
    }
  }
  if (const YAML::Node motion = root["motion"]) read_motion(rd, motion, s);
  read_tasks(rd, root, s, m);
  if (root["max_ticks"]) s.max_ticks = rd.integer32(root["max_ticks"], "max_ticks", 1, 2000000000);
  return s;
}

HexMap build_map(const Scenario& s) {
  HexMap m(s.width, s.height);
  for (const Offset& b : s.blocked) m.set_blocked(m.id(b), true);
  return m;
}

int default_max_ticks(const Scenario& s) {
  // Generous: one robot exploring every cell at the slowest time, walking the whole map between cells.
  const long long cells = static_cast<long long>(s.width) * s.height;
  const long long bound = cells * (s.explore_max + s.width + s.height) + 1000;
  return static_cast<int>(std::min<long long>(bound, 2000000000LL));
}

}  // namespace hexswarm
