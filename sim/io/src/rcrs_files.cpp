#include "rcrs_files.hpp"

#include <pugixml.hpp>
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "hexswarm/core/files.hpp"
#include "hexswarm/io/rcrs_import.hpp"

namespace hexswarm::rcrs {
namespace {

// A gzipped file's text (rcrs-server's maps ship gzipped, as scenarios/rcrs/sources/ keeps them).
std::string gunzipped(const std::string& path) {
  read_file(path);  // the same errors as a plain file's for a file that is not there
  gzFile gz = gzopen(path.c_str(), "rb");
  if (!gz) throw FileError(path + ": error: cannot open the file");
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(gz, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  const bool failed = n < 0;
  gzclose(gz);
  if (failed) throw FileError(path + ": error: not a whole gzip file");
  return text;
}

// A parsed XML file that can say on which line a node stands. Element names are matched by their local
// part: the files bind gml:, rcr: and scenario: prefixes, which another writer may spell otherwise.
class XmlFile {
 public:
  explicit XmlFile(std::string path) : path_(std::move(path)) {
    try {
      text_ = path_.ends_with(".gz") ? gunzipped(path_) : read_file(path_);
    } catch (const FileError& e) {
      throw ImportError(e.what());
    }
    for (std::size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
    const pugi::xml_parse_result r = doc_.load_buffer(text_.data(), text_.size());
    if (!r) fail_at(r.offset, std::string("not well-formed XML: ") + r.description());
  }

  const pugi::xml_document& doc() const { return doc_; }
  const std::string& path() const { return path_; }
  int line(const pugi::xml_node& n) const { return line_at(n.offset_debug()); }

  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& msg) const { fail_at(n.offset_debug(), msg); }

 private:
  // 1 + the newlines before `offset`.
  int line_at(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) - newlines_.begin());
  }
  [[noreturn]] void fail_at(std::ptrdiff_t offset, const std::string& msg) const {
    throw ImportError(path_ + ":" + std::to_string(line_at(offset)) + ": error: " + msg);
  }

  std::string path_;
  std::string text_;
  std::vector<std::ptrdiff_t> newlines_;  // the offset of every '\n', for line numbers
  pugi::xml_document doc_;
};

std::string_view local_name(const char* name) {
  const std::string_view n(name);
  const auto colon = n.find(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

std::vector<pugi::xml_node> children(const pugi::xml_node& parent, std::string_view name) {
  std::vector<pugi::xml_node> out;
  for (const pugi::xml_node& c : parent.children())
    if (c.type() == pugi::node_element && local_name(c.name()) == name) out.push_back(c);
  return out;
}

pugi::xml_node child(const pugi::xml_node& parent, std::string_view name) {
  for (const pugi::xml_node& c : parent.children())
    if (c.type() == pugi::node_element && local_name(c.name()) == name) return c;
  return {};
}

pugi::xml_attribute attribute(const pugi::xml_node& n, std::string_view name) {
  for (const pugi::xml_attribute& a : n.attributes())
    if (local_name(a.name()) == name) return a;
  return {};
}

long long parse_id(const XmlFile& f, const pugi::xml_node& n, std::string_view text, const std::string& what) {
  if (!text.empty() && text.front() == '#') text.remove_prefix(1);
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    f.fail(n, what + " '" + std::string(text) + "' is not an id");
  return v;
}

long long required_id(const XmlFile& f, const pugi::xml_node& n, std::string_view attr, const std::string& what) {
  const pugi::xml_attribute a = attribute(n, attr);
  if (!a) f.fail(n, "<" + std::string(n.name()) + "> has no " + std::string(attr) + " attribute");
  return parse_id(f, n, a.value(), what);
}

double parse_number(const XmlFile& f, const pugi::xml_node& n, std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    f.fail(n, "'" + std::string(text) + "' is not a number");
  return v;
}

struct Edge {
  long long from = 0, to = 0;
};

// An area's outline from its face's directed edges: each edge taken forwards (+) or backwards (-), each
// starting where the one before it ended, the last ending where the first starts.
std::vector<Point> face_ring(const XmlFile& f, const pugi::xml_node& face, const std::unordered_map<long long, Edge>& edges,
                             const std::unordered_map<long long, Point>& nodes) {
  std::vector<long long> ring;
  long long end = 0;
  for (const pugi::xml_node& de : children(face, "directedEdge")) {
    const long long id = required_id(f, de, "href", "edge");
    const auto e = edges.find(id);
    if (e == edges.end()) f.fail(de, "edge " + std::to_string(id) + " is not in the edge list");
    const std::string_view orientation = attribute(de, "orientation").value();
    const Edge directed = orientation == "-" ? Edge{e->second.to, e->second.from} : e->second;
    if (!ring.empty() && directed.from != end)
      f.fail(de, "the outline is broken: edge " + std::to_string(id) + " starts at node " +
                     std::to_string(directed.from) + ", the edge before it ends at node " + std::to_string(end));
    ring.push_back(directed.from);
    end = directed.to;
  }
  if (ring.size() < 3) f.fail(face, "an outline needs at least three edges");
  if (end != ring.front())
    f.fail(face, "the outline is not closed: it ends at node " + std::to_string(end) + ", not at node " +
                     std::to_string(ring.front()));
  std::vector<Point> out;
  for (long long n : ring) out.push_back(nodes.at(n));
  return out;
}

}  // namespace

City read_city(const std::string& gml_path) {
  const XmlFile f(gml_path);
  const pugi::xml_node root = f.doc().document_element();
  if (local_name(root.name()) == "Topology")
    f.fail(root, "this is the RCRSGML 1.0 layout of 2010 (root <Topology>); hexswarm reads the <rcr:map> layout of "
                 "rcrs-server's maps/<city>/map/map.gml");
  if (local_name(root.name()) != "map")
    f.fail(root, "expected a RoboCup Rescue map (root <rcr:map>), found <" + std::string(root.name()) + ">");

  std::unordered_map<long long, Point> nodes;
  for (const pugi::xml_node& n : children(child(root, "nodelist"), "Node")) {
    const long long id = required_id(f, n, "id", "node");
    const pugi::xml_node coords = child(child(child(n, "pointProperty"), "Point"), "coordinates");
    if (!coords) f.fail(n, "node " + std::to_string(id) + " has no <gml:coordinates>");
    const std::string_view text = coords.text().get();
    const auto comma = text.find(',');
    if (comma == std::string_view::npos) f.fail(coords, "expected coordinates as x,y");
    if (!nodes.emplace(id, Point{parse_number(f, coords, text.substr(0, comma)),
                                 parse_number(f, coords, text.substr(comma + 1))})
             .second)
      f.fail(n, "node " + std::to_string(id) + " is defined twice");
  }
  std::unordered_map<long long, Edge> edges;
  for (const pugi::xml_node& e : children(child(root, "edgelist"), "Edge")) {
    const long long id = required_id(f, e, "id", "edge");
    const auto ends = children(e, "directedNode");
    if (ends.size() != 2) f.fail(e, "edge " + std::to_string(id) + " needs two <gml:directedNode>");
    Edge edge;
    for (const pugi::xml_node& d : ends) {
      const long long node = required_id(f, d, "href", "node");
      if (!nodes.count(node)) f.fail(d, "node " + std::to_string(node) + " is not in the node list");
      (std::string_view(attribute(d, "orientation").value()) == "-" ? edge.from : edge.to) = node;
    }
    if (!edges.emplace(id, edge).second) f.fail(e, "edge " + std::to_string(id) + " is defined twice");
  }

  City city;
  city.path = gml_path;
  const std::pair<const char*, AreaKind> lists[] = {
      {"buildinglist", AreaKind::Building}, {"roadlist", AreaKind::Road}, {"spacelist", AreaKind::Space}};
  for (const auto& [list, kind] : lists) {
    const char* item = kind == AreaKind::Building ? "building" : kind == AreaKind::Road ? "road" : "space";
    for (const pugi::xml_node& a : children(child(root, list), item)) {
      Area area;
      area.id = required_id(f, a, "id", item);
      area.kind = kind;
      const pugi::xml_node face = child(a, "Face");
      if (!face) f.fail(a, std::string(item) + " " + std::to_string(area.id) + " has no <gml:Face>");
      area.ring = face_ring(f, face, edges, nodes);
      if (const pugi::xml_attribute floors = attribute(face, "floors")) {
        area.floors = floors.as_int(0);
        if (area.floors < 1) f.fail(face, "floors must be a whole number of at least 1, got '" +
                                              std::string(floors.value()) + "'");
      }
      if (const pugi::xml_attribute code = attribute(face, "buildingcode")) area.code = code.as_int(0);
      if (!city.by_id.emplace(area.id, city.areas.size()).second)
        f.fail(a, "id " + std::to_string(area.id) + " is used twice");
      city.areas.push_back(std::move(area));
    }
  }
  if (city.areas.empty()) f.fail(root, "the map has no buildings, roads or spaces");
  return city;
}

Placement read_placement(const std::string& scenario_path, const City& city) {
  const XmlFile f(scenario_path);
  const pugi::xml_node root = f.doc().document_element();
  if (local_name(root.name()) != "scenario")
    f.fail(root, "expected a RoboCup Rescue scenario (root <scenario:scenario>), found <" + std::string(root.name()) +
                     ">");
  Placement p;
  p.path = scenario_path;
  for (const pugi::xml_node& e : root.children()) {
    if (e.type() != pugi::node_element) continue;
    Entity entity;
    entity.kind = std::string(local_name(e.name()));
    entity.line = f.line(e);
    // Older files name a refuge's building by id= rather than location=.
    const char* attr = attribute(e, "location") ? "location" : "id";
    entity.location = required_id(f, e, attr, "location");
    if (!city.by_id.count(entity.location))
      f.fail(e, entity.kind + " at " + std::to_string(entity.location) + ": no building, road or space of " +
                    city.path + " has that id");
    p.entities.push_back(std::move(entity));
  }
  return p;
}

}  // namespace hexswarm::rcrs
