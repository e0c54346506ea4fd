#include "hexswarm/io/trace.hpp"

#include <zlib.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "hexswarm/radio/knowledge.hpp"
#include "provenance_json.hpp"

namespace hexswarm {

namespace {

using json = nlohmann::ordered_json;

// What a traced robot believed at the last frame: explored cells and its status table.
struct BeliefCopy {
  std::vector<char> explored;
  std::vector<TableEntry> table;
};

json table_entry(RobotId r, const TableEntry& e) {
  return json::array({r, e.cell, e.target, e.heard, static_cast<int>(e.activity), static_cast<int>(e.period),
                      e.listed ? 1 : 0});
}

// What the trace says of a robot, unchanged.
bool same_state(const RobotMark& a, const RobotMark& b) {
  return a.cell == b.cell && a.activity == b.activity && a.period == b.period && a.failed == b.failed &&
         a.target == b.target && a.x == b.x && a.y == b.y && a.heading == b.heading;
}

}  // namespace

struct TraceWriter::State {
  std::string path;
  TraceInfo info;
  gzFile file = nullptr;
  bool started = false;
  std::vector<CellState> cells;  // as of the last frame
  std::vector<FireMark> fire;     // as of the last frame, with a fire
  std::vector<RobotMark> robots;  // as of the last frame
  std::vector<BeliefCopy> beliefs;

  void write(const json& line) {
    const std::string text = line.dump() + "\n";
    if (gzwrite(file, text.data(), static_cast<unsigned>(text.size())) != static_cast<int>(text.size()))
      throw std::runtime_error("cannot write " + path);
  }

  void header(const Frame& f) {
    json h = {{"format", "hexswarm-trace"}, {"version", 1},           {"scenario", info.scenario},
              {"strategy", info.strategy},  {"level", info.level},   {"seed", info.seed},
              {"width", f.width},           {"height", f.height},    {"groups", f.groups},
              {"robots", f.robots.size()},  {"beliefs", info.beliefs},
              {"every", info.every},        {"provenance", provenance_json(info.provenance)}};
    json group = json::array(), blocked = json::array();
    for (const RobotMark& m : f.robots) group.push_back(m.group);
    for (CellId c = 0; c < static_cast<CellId>(f.cells.size()); ++c)
      if (f.cells[c] == CellState::Blocked) blocked.push_back(c);
    h["robot_groups"] = group;
    h["blocked"] = blocked;
    if (!f.fire.empty()) h["fire"] = true;
    if (f.seconds >= 0) {
      h["robot_radius"] = f.robot_radius;
      json rubble = json::array();  // each piece's corners, flat, in cell radii as the poses are
      for (const Outline& o : f.rubble) {
        json piece = json::array();
        for (const auto& [x, y] : o) {
          piece.push_back(x);
          piece.push_back(y);
        }
        rubble.push_back(piece);
      }
      h["rubble"] = rubble;
    }
    write(h);
    fire.assign(f.fire.size(), FireMark::None);
    cells.assign(f.cells.size(), CellState::Unknown);
    for (CellId c = 0; c < static_cast<CellId>(f.cells.size()); ++c)
      if (f.cells[c] == CellState::Blocked) cells[c] = CellState::Blocked;
    beliefs.assign(info.beliefs.size(), BeliefCopy{std::vector<char>(f.cells.size(), 0),
                                                    std::vector<TableEntry>(f.robots.size())});
  }

  json belief_changes(std::size_t k, const Knowledge& knowledge) {
    const RobotId r = info.beliefs[k];
    const Belief& b = knowledge.view(r);
    BeliefCopy& last = beliefs[k];
    json explored = json::array(), forgotten = json::array(), table = json::array();
    for (CellId c = 0; c < static_cast<CellId>(last.explored.size()); ++c) {
      const char now = b.explored(c) ? 1 : 0;
      if (now == last.explored[c]) continue;
      (now ? explored : forgotten).push_back(c);
      last.explored[c] = now;
    }
    for (RobotId o = 0; o < static_cast<RobotId>(last.table.size()); ++o) {
      const TableEntry e = b.entry(o);
      if (e == last.table[o]) continue;
      table.push_back(table_entry(o, e));
      last.table[o] = e;
    }
    json out = json::object();
    if (!explored.empty()) out["explored"] = explored;
    if (!forgotten.empty()) out["forgotten"] = forgotten;
    if (!table.empty()) out["table"] = table;
    return out;
  }
};

std::vector<RobotId> default_traced_beliefs(int robots) {
  constexpr int kEveryBeliefUpTo = 64;
  std::vector<RobotId> out;
  if (robots <= kEveryBeliefUpTo)
    for (RobotId r = 0; r < robots; ++r) out.push_back(r);
  return out;
}

TraceWriter::TraceWriter(const std::string& path, TraceInfo info) : s_(std::make_unique<State>()) {
  s_->path = path;
  s_->info = std::move(info);
  s_->file = gzopen(path.c_str(), "wb6");
  if (!s_->file) throw std::runtime_error("cannot write " + path);
}

TraceWriter::~TraceWriter() {
  if (s_->file) gzclose(s_->file);
}

void TraceWriter::frame(const Frame& f) {
  State& s = *s_;
  if (!s.started) {
    s.header(f);
    s.started = true;
  }
  json line = {{"t", f.time}, {"explored", f.explored_fraction}, {"networks", f.networks}};
  if (f.seconds >= 0) line["seconds"] = f.seconds;
  json cells = json::array();
  for (CellId c = 0; c < static_cast<CellId>(f.cells.size()); ++c)
    if (f.cells[c] != s.cells[c]) {
      cells.push_back(json::array({c, static_cast<int>(f.cells[c])}));
      s.cells[c] = f.cells[c];
    }
  line["cells"] = cells;
  if (!f.fire.empty()) {  // with a fire: the buildings whose fire changed
    json fire = json::array();
    for (CellId c = 0; c < static_cast<CellId>(f.fire.size()); ++c)
      if (f.fire[c] != s.fire[c]) {
        fire.push_back(json::array({c, static_cast<int>(f.fire[c])}));
        s.fire[c] = f.fire[c];
      }
    line["fire"] = fire;
  }
  // Robots whose state changed, each [id, cell, activity, period, failed, target(, x, y, heading)]; all of
  // them in the first frame.
  const bool first = s.robots.empty();
  json robots = json::array();
  for (RobotId id = 0; id < static_cast<RobotId>(f.robots.size()); ++id) {
    const RobotMark& m = f.robots[id];
    if (!first && same_state(m, s.robots[id])) continue;
    json r = json::array(
        {id, m.cell, static_cast<int>(m.activity), static_cast<int>(m.period), m.failed ? 1 : 0, m.target});
    if (m.placed) {
      r.push_back(m.x);
      r.push_back(m.y);
      r.push_back(m.heading);
    }
    robots.push_back(std::move(r));
  }
  s.robots = f.robots;
  line["robots"] = robots;
  json links = json::array();
  for (const auto& [a, b] : f.links) {
    links.push_back(a);
    links.push_back(b);
  }
  line["links"] = links;
  if (!f.tasks.empty()) {
    json tasks = json::array();
    for (const TaskMark& t : f.tasks) {
      tasks.push_back(json::array({t.cell, static_cast<int>(t.state), t.crew_on_site, t.needs}));
      if (t.health >= 0) tasks.back().push_back(std::lround(t.health * 10000));  // hit points, of 10,000
    }
    line["tasks"] = tasks;
  }
  if (f.knowledge && !s.info.beliefs.empty()) {
    json beliefs = json::object();
    for (std::size_t k = 0; k < s.info.beliefs.size(); ++k) {
      json changes = s.belief_changes(k, *f.knowledge);
      if (!changes.empty()) beliefs[std::to_string(s.info.beliefs[k])] = changes;
    }
    line["beliefs"] = beliefs;
  }
  s.write(line);
}

void TraceWriter::close() {
  if (!s_->file) return;
  const int rc = gzclose(s_->file);
  s_->file = nullptr;
  if (rc != Z_OK) throw std::runtime_error("cannot write " + s_->path);
}

std::vector<std::string> read_trace_lines(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot read " + path);
  std::vector<std::string> lines;
  std::string line;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(f, buffer, sizeof buffer)) > 0)
    for (int i = 0; i < n; ++i) {
      if (buffer[i] == '\n') {
        lines.push_back(std::move(line));
        line.clear();
      } else {
        line += buffer[i];
      }
    }
  gzclose(f);
  if (n < 0) throw std::runtime_error("cannot read " + path + ": not a whole gzip file");
  return lines;
}

}  // namespace hexswarm
