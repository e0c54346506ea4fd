#include "hexswarm/io/rcrs_import.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <iomanip>
#include <sstream>

#include "hex_overlay.hpp"
#include "hexswarm/api/tasks.hpp"
#include "rcrs_files.hpp"
#include "rcrs_config.hpp"

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace hexswarm {
namespace {

using P = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<P>;
using Box = bg::model::box<P>;
using rcrs::AreaKind;

// A site holds the task's cell and its six neighbours.
constexpr int kSiteCells = 7;

MapBounds city_bounds(const rcrs::City& city, const std::optional<MapWindow>& clip) {
  MapBounds b{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
              std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const rcrs::Area& a : city.areas)
    for (const rcrs::Point& p : a.ring) {
      b.min_x = std::min(b.min_x, p.x), b.max_x = std::max(b.max_x, p.x);
      b.min_y = std::min(b.min_y, p.y), b.max_y = std::max(b.max_y, p.y);
    }
  if (clip) {
    b.min_x = std::max(b.min_x, clip->x0), b.max_x = std::min(b.max_x, clip->x1);
    b.min_y = std::max(b.min_y, clip->y0), b.max_y = std::min(b.max_y, clip->y1);
  }
  return b;
}

// The grid over the city (hex_overlay.hpp), in Boost.Geometry's terms for the areas' polygons.
class Overlay {
 public:
  Overlay(const rcrs::City& city, double cell, const std::optional<MapWindow>& clip)
      : hex_(city_bounds(city, clip), cell) {}
  int width() const { return hex_.width(); }
  int height() const { return hex_.height(); }
  Box bounds() const {
    const MapBounds& b = hex_.bounds();
    return {{b.min_x, b.min_y}, {b.max_x, b.max_y}};
  }
  P centre(Offset o) const {
    const Eigen::Vector2d c = hex_.centre(o);
    return {c.x(), c.y()};
  }
  Polygon hexagon(Offset o) const {
    Polygon h;
    for (const Eigen::Vector2d& c : hex_.corners(o)) h.outer().push_back({c.x(), c.y()});
    h.outer().push_back(h.outer().front());
    bg::correct(h);
    return h;
  }

 private:
  HexOverlay hex_;
};

Polygon to_polygon(const rcrs::Area& a) {
  Polygon poly;
  for (const rcrs::Point& p : a.ring) poly.outer().push_back({p.x, p.y});
  poly.outer().push_back(poly.outer().front());
  bg::correct(poly);
  return poly;
}

// The half-octave bins of building explore times: [1, 1], [2, 2], [3, 3], [4, 5], [6, 7], [8, 10], ...
// A cell whose floor area needs t grid steps draws its time uniformly from the bin holding t.
std::vector<std::pair<int, int>> explore_bins(int slowest) {
  std::vector<int> starts;
  for (int k = 0;; ++k) {
    const int b = static_cast<int>(std::lround(std::pow(2.0, k / 2.0)));
    if (starts.empty() || b > starts.back()) starts.push_back(b);
    if (b > slowest) break;
  }
  std::vector<std::pair<int, int>> bins;
  for (std::size_t i = 0; i + 1 < starts.size(); ++i) bins.emplace_back(starts[i], starts[i + 1] - 1);
  return bins;
}

constexpr char kRoad = '.';
constexpr char kBlocked = '#';
constexpr std::string_view kBuildingSymbols = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";

std::string plural(int n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "3 civilian, 1 firestation": counts by kind, as the files name the kinds.
std::string counts(const std::map<std::string, int>& by_kind) {
  std::string list;
  for (const auto& [kind, n] : by_kind) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
  return list;
}

std::string city_name(const std::string& gml_path) {
  // rcrs-server keeps maps/<city>/map/map.gml: the city is the folder above map/.
  std::filesystem::path p = std::filesystem::path(gml_path).parent_path();
  if (p.filename() == "map") p = p.parent_path();
  const std::string name = p.filename().string();
  return name.empty() ? std::filesystem::path(gml_path).stem().string() : name;
}

// The robot types the three kinds of RoboCup Rescue agent become, in the order the groups are written.
const std::vector<std::pair<std::string, std::string>>& agent_kinds() {
  static const std::vector<std::pair<std::string, std::string>> kinds = {
      {"firebrigade", "fire_brigade"}, {"policeforce", "police_force"}, {"ambulanceteam", "ambulance_team"}};
  return kinds;
}

class Importer {
 public:
  Importer(const rcrs::City& city, const RcrsOptions& o) : city_(city), o_(o), grid_(city, o.cell, o.clip), map_(1, 1) {
    out_.name = city_name(city.path);
    out_.cell = o.cell;
    out_.width = grid_.width();
    out_.height = grid_.height();
    map_ = HexMap(out_.width, out_.height);
  }

  RcrsImport run(const rcrs::Placement* placement) {
    classify_cells();
    keep_largest_part();
    write_terrain();
    if (o_.spreading_fires) describe_buildings();
    if (placement) {
      const rcrs::Placement kept = inside_clip(*placement);
      place_agents(kept);
      place_tasks(kept);
      list_other_kinds(kept);
    }
    read_config();
    if (out_.groups.empty()) {
      // Without agents the scenario still needs a team: one robot per refuge would be arbitrary, so the
      // user is told to add one.
      out_.notes.push_back("no agents were placed: give the scenario a robots: section before running it");
    }
    out_.summary.push_back("Areas: " + std::to_string(out_.buildings) + " buildings, " + std::to_string(out_.roads) +
                           " roads, " + std::to_string(out_.spaces) + " spaces. Cells: " +
                           std::to_string(out_.road_cells) + " road, " + std::to_string(out_.building_cells) +
                           " building, " + std::to_string(out_.blocked_cells) + " blocked (" +
                           std::to_string(out_.dropped_cells) + " of them cut off).");
    return std::move(out_);
  }

 private:
  bool in_bounds(std::size_t area) const { return bg::intersects(polygons_[area], grid_.bounds()); }

  // The entities on areas that reach into --clip's window (all without one); the others are counted by kind.
  rcrs::Placement inside_clip(const rcrs::Placement& p) {
    rcrs::Placement kept{p.path, {}};
    std::map<std::string, int> outside;
    for (const rcrs::Entity& e : p.entities) {
      if (in_bounds(city_.by_id.at(e.location)))
        kept.entities.push_back(e);
      else
        ++outside[e.kind];
    }
    if (!outside.empty()) out_.notes.push_back("outside --clip, not imported: " + counts(outside));
    return kept;
  }

  // Per cell: which area its centre lies in (-1: none), and the floor area of buildings inside its hexagon.
  void classify_cells() {
    std::vector<std::pair<Box, std::size_t>> boxes;
    polygons_.reserve(city_.areas.size());
    for (std::size_t i = 0; i < city_.areas.size(); ++i) {
      polygons_.push_back(to_polygon(city_.areas[i]));
      boxes.emplace_back(bg::return_envelope<Box>(polygons_.back()), i);
      if (!in_bounds(i)) continue;
      const AreaKind k = city_.areas[i].kind;
      ++(k == AreaKind::Building ? out_.buildings : k == AreaKind::Road ? out_.roads : out_.spaces);
    }
    const bgi::rtree<std::pair<Box, std::size_t>, bgi::rstar<16>> index(boxes.begin(), boxes.end());
    area_of_.assign(map_.cell_count(), -1);
    floor_area_.assign(map_.cell_count(), 0.0);
    int invalid = 0;
    std::vector<std::pair<Box, std::size_t>> hits;
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      const Offset o = map_.offset(c);
      const P centre = grid_.centre(o);
      if (!bg::covered_by(centre, grid_.bounds())) continue;  // past the map's (or the window's) edge
      const Polygon hex = grid_.hexagon(o);
      hits.clear();
      index.query(bgi::intersects(bg::return_envelope<Box>(hex)), std::back_inserter(hits));
      // Ties (a centre on a shared edge) go to the area listed first: buildings, then roads, then spaces.
      std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
      for (const auto& [box, i] : hits) {
        const rcrs::Area& a = city_.areas[i];
        if (area_of_[c] < 0 && bg::covered_by(centre, polygons_[i])) area_of_[c] = static_cast<int>(i);
        if (a.kind != AreaKind::Building) continue;
        if (!bg::is_valid(polygons_[i])) {
          // A self-crossing outline has no reliable intersection: count it whole where its centre is.
          invalid += area_of_[c] == static_cast<int>(i);
          if (area_of_[c] == static_cast<int>(i)) floor_area_[c] += bg::area(hex) * a.floors;
          continue;
        }
        std::vector<Polygon> inside;
        bg::intersection(hex, polygons_[i], inside);
        for (const Polygon& part : inside) floor_area_[c] += bg::area(part) * a.floors;
      }
    }
    if (invalid > 0)
      out_.notes.push_back("cells in buildings with a self-crossing outline, each counting its whole hexagon as floor: " +
                           std::to_string(invalid));
  }

  bool passable(CellId c) const { return area_of_[c] >= 0; }
  bool building(CellId c) const { return passable(c) && city_.areas[area_of_[c]].kind == AreaKind::Building; }

  // Passable cells not connected to the largest part are dropped (blocked): no robot could reach them.
  void keep_largest_part() {
    std::vector<char> open(static_cast<std::size_t>(map_.cell_count()));
    for (CellId c = 0; c < map_.cell_count(); ++c) open[c] = passable(c);
    const Parts parts = connected_parts(map_, open);
    const std::vector<int>& part = parts.part;
    const std::vector<int>& sizes = parts.sizes;
    if (sizes.empty()) throw ImportError(city_.path + ": error: no cell centre lies in a road, space or building at --cell " +
                                         std::to_string(o_.cell) + "; try a smaller cell");
    const int largest = parts.largest;
    int dropped_buildings = 0;
    std::vector<P> first_cell(sizes.size(), P(0, 0));  // where each part starts (its lowest cell id)
    std::vector<bool> seen(sizes.size(), false);
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      if (!passable(c) || part[c] == largest) continue;
      if (!seen[part[c]]) seen[part[c]] = true, first_cell[part[c]] = grid_.centre(map_.offset(c));
      dropped_buildings += building(c);
      area_of_[c] = -1;
      ++out_.dropped_cells;
    }
    if (sizes.size() > 1) note_dropped_parts(sizes, largest, first_cell, dropped_buildings);
    for (CellId c = 0; c < map_.cell_count(); ++c) map_.set_blocked(c, !passable(c));
  }

  void note_dropped_parts(const std::vector<int>& sizes, int largest, const std::vector<P>& first_cell,
                          int dropped_buildings) {
    out_.notes.push_back("dropped " + plural(static_cast<int>(sizes.size()) - 1, "part", "parts") +
                         " cut off from the largest: " + plural(out_.dropped_cells, "cell", "cells") + " (" +
                         std::to_string(dropped_buildings) + " in buildings), now blocked; a smaller --cell " +
                         "keeps narrow streets open");
    // Which parts, the largest first, where their first cell's centre is in the map's metres.
    std::vector<int> order;
    for (int i = 0; i < static_cast<int>(sizes.size()); ++i)
      if (i != largest) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sizes[a] > sizes[b]; });
    constexpr std::size_t kListed = 5;
    std::ostringstream parts;
    parts << std::fixed << std::setprecision(0);
    for (std::size_t k = 0; k < std::min(order.size(), kListed); ++k)
      parts << (k ? "; " : "") << plural(sizes[order[k]], "cell", "cells") << " from (" << first_cell[order[k]].x()
            << ", " << first_cell[order[k]].y() << ") m";
    if (order.size() > kListed) parts << "; and " << order.size() - kListed << " smaller";
    out_.notes.push_back("  the parts dropped: " + parts.str());
  }

  void write_terrain() {
    std::vector<int> steps(map_.cell_count(), 0);
    int slowest = 1;
    for (CellId c = 0; c < map_.cell_count(); ++c)
      if (building(c)) {
        steps[c] = std::max(1, static_cast<int>(std::lround(floor_area_[c] / o_.floor_area_per_step)));
        slowest = std::max(slowest, steps[c]);
      }
    const auto bins = explore_bins(slowest);
    if (bins.size() > kBuildingSymbols.size())
      throw ImportError(city_.path + ": error: buildings need up to " + std::to_string(slowest) +
                        " grid steps, more explore-time classes than the terrain has letters; raise " +
                        "--floor-area-per-step");
    out_.legend.push_back({kRoad, false, o_.road_time, o_.road_time, "road or open space"});
    out_.legend.push_back({kBlocked, true, 0, 0, "outside every area, or cut off"});
    std::vector<bool> used(bins.size(), false);
    std::vector<char> symbol(map_.cell_count(), kBlocked);
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      if (!passable(c)) {
        ++out_.blocked_cells;
        continue;
      }
      if (!building(c)) {
        symbol[c] = kRoad;
        ++out_.road_cells;
        continue;
      }
      const auto bin = std::find_if(bins.begin(), bins.end(), [&](const auto& b) { return steps[c] <= b.second; });
      const std::size_t k = static_cast<std::size_t>(bin - bins.begin());
      used[k] = true;
      symbol[c] = kBuildingSymbols[k];
      ++out_.building_cells;
    }
    for (std::size_t k = 0; k < bins.size(); ++k)
      if (used[k]) {
        const double lo = bins[k].first * o_.floor_area_per_step, hi = (bins[k].second + 0.5) * o_.floor_area_per_step;
        out_.legend.push_back({kBuildingSymbols[k], false, bins[k].first, bins[k].second,
                               "building, about " + std::to_string(std::lround(lo)) + "-" +
                                   std::to_string(std::lround(hi)) + " m^2 of floor in the cell"});
      }
    for (int row = 0; row < out_.height; ++row) {
      std::string line;
      for (int col = 0; col < out_.width; ++col) line += symbol[map_.id({col, row})];
      out_.rows.push_back(std::move(line));
    }
  }

  // The civilians' and fires' parameters from the map's config folder, for the sections written.
  void read_config() {
    if (o_.config_dir.empty()) return;
    if (!out_.civilians.empty()) out_.civilian_keys = rcrs::civilian_keys(o_.config_dir);
    if (out_.fire) out_.fire_keys = rcrs::fire_keys(o_.config_dir);
    if (out_.civilians.empty() && !out_.fire)
      out_.notes.push_back("--config " + o_.config_dir + " unused: its keys are for --civilians buried and --fires spread");
  }

  // The fire: section's buildings: each building of the city over the cells whose centre lies in it,
  // with the floor those cells hold and its outline's length.
  void describe_buildings() {
    ImportedFire f;
    f.random_starts = o_.fire_starts;
    f.needs = {{"fire_brigade", 1}};
    std::map<int, std::size_t> of_area;  // area -> its building in f.buildings
    int not_wood = 0;
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      if (!building(c)) continue;
      const auto [at, fresh] = of_area.try_emplace(area_of_[c], f.buildings.size());
      if (fresh) {
        not_wood += city_.areas[area_of_[c]].code != 0;
        ImportedBuilding b;
        b.walls = static_cast<double>(bg::perimeter(polygons_[area_of_[c]]));
        b.origin = area_name(city_.areas[area_of_[c]].id);
        f.buildings.push_back(std::move(b));
      }
      f.buildings[at->second].cells.push_back(map_.offset(c));
      f.buildings[at->second].floor += floor_area_[c];
    }
    if (not_wood > 0)
      out_.notes.push_back(plural(not_wood, "building", "buildings") +
                           " of steel or concrete (rcr:buildingcode 1 or 2), burning as wood: the fire: section has one material");
    out_.fire = std::move(f);
  }

  P centroid(long long area_id) const {
    P c(0, 0);
    bg::centroid(polygons_[city_.by_id.at(area_id)], c);
    return c;
  }

  // The passable cell whose centre is nearest `p`, of those in area `only` (-1: of all), and how far.
  std::pair<CellId, double> nearest_cell(const P& p, int only) const {
    CellId best = kNoCell;
    double best_d = 0;
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      if (!passable(c) || (only >= 0 && area_of_[c] != only)) continue;
      const double d = bg::distance(grid_.centre(map_.offset(c)), p);
      if (best == kNoCell || d < best_d) best = c, best_d = d;
    }
    return {best, best_d};
  }

  // The cell an entity stands for: of the passable cells whose centre lies in its area, the one nearest the
  // area's centroid; for an area no centre lies in, the passable cell nearest its centroid if it is within
  // two cells, else none (the area is too far from the kept streets).
  CellId anchor(long long area_id) {
    if (const auto it = anchors_.find(area_id); it != anchors_.end()) return it->second;
    const P at = centroid(area_id);
    CellId found = nearest_cell(at, static_cast<int>(city_.by_id.at(area_id))).first;
    if (found == kNoCell) {
      const auto [near, d] = nearest_cell(at, -1);
      if (d <= 2 * o_.cell) found = near;
    }
    anchors_.emplace(area_id, found);
    return found;
  }

  // The first cell from `from` outwards (nearest first, ties by id) that `accept` takes.
  template <class Accept>
  CellId nearest_from(CellId from, Accept&& accept) {
    return PathFinder(map_).nearest(from, std::forward<Accept>(accept));
  }

  void place_agents(const rcrs::Placement& p) {
    std::vector<long long> refuges;
    for (const rcrs::Entity& e : p.entities)
      if (e.kind == "refuge") refuges.push_back(e.location);
    const bool at_refuges = o_.start == RcrsStart::Refuges;
    if (at_refuges && refuges.empty())
      throw ImportError(p.path + ": error: --start refuges, but the scenario has no refuge");
    if (o_.start == RcrsStart::Line || o_.start == RcrsStart::Corner || o_.start == RcrsStart::Center) {
      // The reader places the team; only the groups' sizes come from the file.
      out_.team_start = o_.start == RcrsStart::Line ? "line" : o_.start == RcrsStart::Corner ? "corner" : "center";
      for (const auto& kind : agent_kinds()) {
        const auto n =
            std::count_if(p.entities.begin(), p.entities.end(), [&](const auto& e) { return e.kind == kind.first; });
        if (n > 0) out_.groups.push_back({kind.second, static_cast<int>(n), {}});
      }
      return;
    }
    std::vector<char> taken(map_.cell_count(), 0);
    int moved = 0, agent = 0;
    for (const auto& [kind, type] : agent_kinds()) {
      ImportedGroup g{type, 0, {}};
      for (const rcrs::Entity& e : p.entities) {
        if (e.kind != kind) continue;
        const long long where = at_refuges ? refuges[agent % refuges.size()] : e.location;
        ++agent;
        CellId from = anchor(where);
        if (from == kNoCell) {
          // The agent's area was cut off: it starts on the kept cell nearest to it.
          ++moved;
          from = nearest_cell(centroid(where), -1).first;
        }
        const CellId c = nearest_from(from, [&](CellId x, int) { return !taken[x]; });
        if (c == kNoCell)
          throw ImportError(p.path + ":" + std::to_string(e.line) + ": error: no free cell is left for this " + kind);
        taken[c] = 1;
        g.start.push_back(map_.offset(c));
        ++g.count;
      }
      if (!g.start.empty()) out_.groups.push_back(std::move(g));
    }
    if (moved > 0)
      out_.notes.push_back("agents placed in a dropped part, started on the nearest kept cell instead: " +
                           std::to_string(moved));
  }

  int team(const std::string& type) const {
    for (const ImportedGroup& g : out_.groups)
      if (g.type == type) return g.count;
    return 0;
  }

  // "building 1234", as the file names the area.
  std::string area_name(long long id) const {
    const rcrs::Area& a = city_.areas[city_.by_id.at(id)];
    return (a.kind == AreaKind::Building ? "building " : a.kind == AreaKind::Road ? "road " : "space ") + std::to_string(id);
  }

  // Civilians and fires, one task per area that holds some: civilians need ambulance teams and take
  // civilian_time each; a fire needs fire brigades for fire_time.
  void place_tasks(const rcrs::Placement& p) {
    struct Work {
      int civilians = 0;
      bool fire = false;
    };
    std::vector<long long> order;
    std::map<long long, Work> work;
    std::vector<long long> buried;  // civilians' areas, one entry a civilian, with --civilians buried
    std::vector<long long> burning;  // fires' buildings, with --fires spread
    for (const rcrs::Entity& e : p.entities) {
      if (e.kind != "civilian" && e.kind != "fire") continue;
      if (e.kind == "civilian" && o_.buried_civilians) {
        buried.push_back(e.location);
        continue;
      }
      if (e.kind == "fire" && out_.fire) {
        burning.push_back(e.location);
        continue;
      }
      if (!work.count(e.location)) order.push_back(e.location);
      Work& w = work[e.location];
      if (e.kind == "civilian")
        ++w.civilians;
      else
        w.fire = true;
    }
    const int ambulances = std::min({team("ambulance_team"), o_.rescuers, kSiteCells});
    const int brigades = std::min({team("fire_brigade"), o_.fire_crew, kSiteCells});
    int unsolvable_civilians = 0, unsolvable_fires = 0, cut_off = 0;
    std::vector<char> has_task(map_.cell_count(), 0);
    for (const long long where : order) {
      const Work& w = work[where];
      ImportedTask t;
      const int rescuers = w.civilians > 0 ? std::min(w.civilians, ambulances) : 0;
      if (rescuers > 0) t.needs.emplace_back("ambulance_team", rescuers);
      if (w.fire && brigades > 0) t.needs.emplace_back("fire_brigade", std::min(brigades, kSiteCells - rescuers));
      unsolvable_civilians += ambulances == 0 ? w.civilians : 0;
      unsolvable_fires += w.fire && brigades == 0;
      if (t.needs.empty()) continue;
      const CellId from = anchor(where);
      if (from == kNoCell) {
        ++cut_off;
        continue;
      }
      int size = 0;
      for (const auto& n : t.needs) size += n.second;
      const CellId c = nearest_from(from, [&](CellId x, int) { return !has_task[x] && site_size(map_, x) >= size; });
      if (c == kNoCell) {
        ++cut_off;
        continue;
      }
      has_task[c] = 1;
      t.cell = map_.offset(c);
      t.duration = (ambulances > 0 ? w.civilians * o_.civilian_time : 0) + (w.fire && brigades > 0 ? o_.fire_time : 0);
      t.origin = (w.civilians > 0 ? plural(w.civilians, "civilian", "civilians") : std::string()) +
                 (w.civilians > 0 && w.fire ? " and " : "") + (w.fire ? "a fire" : "") + " in " + area_name(where);
      out_.tasks.push_back(std::move(t));
    }
    // Buried civilians lie one a cell: each on the nearest cell to its area that holds no task or civilian.
    if (ambulances == 0) {
      unsolvable_civilians += static_cast<int>(buried.size());
    } else if (!buried.empty()) {
      out_.civilian_needs = {{"ambulance_team", 1}};
      for (const long long where : buried) {
        const CellId from = anchor(where);
        const CellId c = from == kNoCell ? kNoCell : nearest_from(from, [&](CellId x, int) { return !has_task[x]; });
        if (c == kNoCell) {
          ++cut_off;
          continue;
        }
        has_task[c] = 1;
        out_.civilians.push_back({map_.offset(c), area_name(where)});
      }
    }
    // Fires that spread start on the building cell nearest their building's, one a cell.
    for (const long long where : burning) {
      const CellId from = anchor(where);
      const CellId c = from == kNoCell ? kNoCell : nearest_from(from, [&](CellId x, int) {
        return building(x) && std::none_of(out_.fire->starts.begin(), out_.fire->starts.end(),
                                           [&](const auto& s) { return s.first == map_.offset(x); });
      });
      if (c == kNoCell) {
        ++cut_off;
        continue;
      }
      out_.fire->starts.emplace_back(map_.offset(c), area_name(where));
    }
    if (out_.fire && brigades == 0) {
      out_.notes.push_back("no fire: section: the team has no fire brigade to put fires out");
      out_.fire.reset();
    }
    if (unsolvable_civilians > 0)
      out_.notes.push_back(plural(unsolvable_civilians, "civilian", "civilians") +
                           " not imported: the team has no ambulance team to rescue them");
    if (unsolvable_fires > 0)
      out_.notes.push_back(plural(unsolvable_fires, "fire", "fires") + " not imported: the team has no fire brigade");
    if (cut_off > 0)
      out_.notes.push_back((o_.buried_civilians ? "tasks and civilians" : "tasks") +
                           std::string(" not imported, their area lying in a dropped part: ") + std::to_string(cut_off));
  }

  // Entities that are not agents, civilians, fires or refuges: centres (which do not move), hydrants and
  // whatever a newer file may hold, counted by kind so that nothing is dropped silently.
  void list_other_kinds(const rcrs::Placement& p) {
    std::map<std::string, int> other;
    for (const rcrs::Entity& e : p.entities) {
      const bool known = e.kind == "civilian" || e.kind == "fire" || e.kind == "refuge" ||
                         std::any_of(agent_kinds().begin(), agent_kinds().end(),
                                     [&](const auto& k) { return k.first == e.kind; });
      if (!known) ++other[e.kind];
    }
    if (!other.empty()) out_.notes.push_back("not imported, no counterpart in hexswarm: " + counts(other));
  }

  const rcrs::City& city_;
  const RcrsOptions& o_;
  Overlay grid_;
  HexMap map_;
  RcrsImport out_;
  std::vector<Polygon> polygons_;
  std::vector<int> area_of_;
  std::vector<double> floor_area_;
  std::map<long long, CellId> anchors_;
};

}  // namespace

RcrsImport import_rcrs(const std::string& gml_path, const std::string& scenario_path, const RcrsOptions& options) {
  const rcrs::City city = rcrs::read_city(gml_path);
  if (const auto& w = options.clip) {
    const Overlay whole(city, options.cell, std::nullopt);
    const Box map = whole.bounds();
    if (!(w->x0 < w->x1 && w->y0 < w->y1) || !bg::intersects(Box{{w->x0, w->y0}, {w->x1, w->y1}}, map)) {
      std::ostringstream os;
      os << gml_path << ": error: --clip " << w->x0 << "," << w->y0 << "," << w->x1 << "," << w->y1
         << " is not a window X0,Y0,X1,Y1 (X0 < X1, Y0 < Y1) on the map, which spans " << map.min_corner().x() << ","
         << map.min_corner().y() << " to " << map.max_corner().x() << "," << map.max_corner().y() << " m";
      throw ImportError(os.str());
    }
  }
  const Overlay probe(city, options.cell, options.clip);
  if (probe.width() > 4096 || probe.height() > 4096)
    throw ImportError(gml_path + ": error: at --cell " + std::to_string(options.cell) + " the map is " +
                      std::to_string(probe.width()) + " x " + std::to_string(probe.height()) +
                      " cells, more than the 4096 a side a scenario allows; use a larger cell");
  if (scenario_path.empty()) return Importer(city, options).run(nullptr);
  const rcrs::Placement placement = rcrs::read_placement(scenario_path, city);
  return Importer(city, options).run(&placement);
}

}  // namespace hexswarm
