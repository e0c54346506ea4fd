#include "hexswarm/io/map_import.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "hex_overlay.hpp"
#include "occupancy.hpp"

namespace hexswarm {
namespace {

using occupancy::Pixel;
using occupancy::Raster;

// The drivable core of a passable cell: a disk about its centre of this many cell radii must be free.
// The motion level's rubble pieces, which the crowd validation drove through, reach no nearer the centre
// (0.72 R out, at most 0.12 R across), and a robot passing one that stands on the centre stays within it.
constexpr double kCore = 0.6;

// The motion level's defaults were validated on cells of 1 m radius (docs/crowds.md): on smaller cells
// the import scales every length and speed with the cell, so that the world is the validated one in
// miniature (a time step moves a robot the same share of its body and margin).
constexpr double kValidatedCellRadius = 1.0;
struct ScaledKey {
  const char* key;
  double at_validated_size;
};
constexpr ScaledKey kScaled[] = {{"robot_radius", 0.15}, {"safety_margin", 0.03}, {"wheel_base", 0.25},
                                 {"max_speed", 0.5},     {"max_accel", 1.0},      {"sensor_range", 1.0}};

std::string fixed(double v, int decimals) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(decimals);
  os << v;
  return os.str();
}

std::string plural(int n, const std::string& one) { return std::to_string(n) + " " + one + (n == 1 ? "" : "s"); }

MapFormat format_of(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") return MapFormat::Ros;
  if (ext == ".map") return MapFormat::MovingAi;
  return MapFormat::Image;
}

// The raster's extent in the map's metres, and the part of it the grid covers (--clip's window on it).
MapBounds extent(const Raster& r) {
  return {r.origin_x, r.origin_y, r.origin_x + r.width * r.resolution, r.origin_y + r.height * r.resolution};
}
MapBounds window(const Raster& r, const std::optional<MapWindow>& clip) {
  MapBounds b = extent(r);
  if (clip) {
    b.min_x = std::max(b.min_x, clip->x0), b.max_x = std::min(b.max_x, clip->x1);
    b.min_y = std::max(b.min_y, clip->y0), b.max_y = std::min(b.max_y, clip->y1);
  }
  return b;
}

class Importer {
 public:
  Importer(Raster raster, const MapOptions& o, const std::string& path)
      : r_(std::move(raster)), o_(o), path_(path), grid_(window(r_, o.clip), o.cell), map_(grid_.width(), grid_.height()) {
    R_ = grid_.layout().cell_radius();
    scale_ = std::min(1.0, R_ / kValidatedCellRadius);
    body_ = (kScaled[0].at_validated_size + kScaled[1].at_validated_size) * scale_;
  }

  MapImport run() {
    count_pixels();
    test_cores();
    clear_lanes();
    keep_largest_part();
    write_terrain();
    write_obstacles();
    place_team();
    out_.summary.push_back("Source: " + std::to_string(r_.width) + " x " + std::to_string(r_.height) + " pixels at " +
                           fixed(r_.resolution, 3) + " m. Cells at " + fixed(o_.cell, 3) + " m: " +
                           std::to_string(out_.free_cells) + " passable, " + std::to_string(out_.blocked_cells) +
                           " blocked (" + std::to_string(out_.dropped_cells) + " of them cut off, " +
                           std::to_string(out_.lane_cells) + " for a lane a robot could not drive). " +
                           std::to_string(out_.obstacles.size()) + " boxes of occupied pixels in passable cells.");
    out_.notes.insert(out_.notes.begin(), r_.notes.begin(), r_.notes.end());
    out_.pixel_width = r_.width, out_.pixel_height = r_.height, out_.resolution = r_.resolution;
    return std::move(out_);
  }

  int width() const { return grid_.width(); }
  int height() const { return grid_.height(); }

 private:
  // The map's metres of a pixel's centre.
  Eigen::Vector2d pixel_centre(int col, int row) const {
    return {r_.origin_x + (col + 0.5) * r_.resolution, r_.origin_y + (r_.height - row - 0.5) * r_.resolution};
  }
  bool in_bounds(const Eigen::Vector2d& p) const {
    const MapBounds& b = grid_.bounds();
    return p.x() >= b.min_x && p.x() <= b.max_x && p.y() >= b.min_y && p.y() <= b.max_y;
  }
  bool slow(Pixel p) const { return p == Pixel::Trees || p == Pixel::Swamp || p == Pixel::Water; }
  // What a robot cannot drive through: occupied, unknown unless taken as rubble, a MovingAI class blocked.
  bool blocking(Pixel p) const {
    switch (p) {
      case Pixel::Free: return false;
      case Pixel::Occupied: return true;
      case Pixel::Unknown: return o_.unknown == UnknownAs::Blocked;
      case Pixel::Swamp: return o_.slow == SlowTerrain::Blocked;
      case Pixel::Trees:
      case Pixel::Water: return o_.slow != SlowTerrain::Slow;
    }
    return true;
  }
  // Whether a robot's body fits along segment a-b (a disk about a when a == b): no blocking pixel's square
  // within `half_width` of it, nor ground off the map or outside --clip.
  bool drivable(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double half_width) const {
    const double res = r_.resolution;
    const int c0 = static_cast<int>(std::floor((std::min(a.x(), b.x()) - half_width - r_.origin_x) / res));
    const int c1 = static_cast<int>(std::floor((std::max(a.x(), b.x()) + half_width - r_.origin_x) / res));
    const int top = r_.height - 1;
    const int r0 = top - static_cast<int>(std::floor((std::max(a.y(), b.y()) + half_width - r_.origin_y) / res));
    const int r1 = top - static_cast<int>(std::floor((std::min(a.y(), b.y()) - half_width - r_.origin_y) / res));
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) {
        const Eigen::Vector2d lo(r_.origin_x + col * res, r_.origin_y + (r_.height - row - 1) * res);
        if (distance_to_box(a, b, lo, lo + Eigen::Vector2d(res, res)) > half_width) continue;
        const bool on = col >= 0 && row >= 0 && col < r_.width && row < r_.height;
        if (!on || !in_bounds(pixel_centre(col, row)) || blocking(r_.at(col, row))) return false;
      }
    return true;
  }

  // The distance between segment a-b and the box [lo, hi]: 0 when they meet, else attained at an end of
  // the segment or a corner of the box.
  static double distance_to_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                                const Eigen::Vector2d& hi) {
    // Where the segment meets the box, by clipping its parameter range against each slab.
    double t0 = 0, t1 = 1;
    const Eigen::Vector2d d = b - a;
    bool meets = true;
    for (int k = 0; k < 2 && meets; ++k) {
      if (d[k] == 0) {
        meets = a[k] >= lo[k] && a[k] <= hi[k];
        continue;
      }
      double u = (lo[k] - a[k]) / d[k], v = (hi[k] - a[k]) / d[k];
      if (u > v) std::swap(u, v);
      t0 = std::max(t0, u), t1 = std::min(t1, v);
      meets = t0 <= t1;
    }
    if (meets) return 0.0;
    auto to_box = [&](const Eigen::Vector2d& p) { return (p - p.cwiseMax(lo).cwiseMin(hi)).norm(); };
    auto to_segment = [&](const Eigen::Vector2d& p) {
      const double len2 = d.squaredNorm();
      const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      return (p - (a + t * d)).norm();
    };
    double best = std::min(to_box(a), to_box(b));
    for (const Eigen::Vector2d& corner : {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())})
      best = std::min(best, to_segment(corner));
    return best;
  }

  void count_pixels() {
    const std::size_t n = static_cast<std::size_t>(map_.cell_count());
    free_.assign(n, 0), unknown_.assign(n, 0), slow_count_.assign(n, {0, 0, 0});
    for (int row = 0; row < r_.height; ++row)
      for (int col = 0; col < r_.width; ++col) {
        const Eigen::Vector2d p = pixel_centre(col, row);
        if (!in_bounds(p)) continue;
        const Offset o = grid_.cell_at(p);
        if (!map_.contains(o)) continue;
        const CellId c = map_.id(o);
        const Pixel px = r_.at(col, row);
        if (!blocking(px)) ++free_[c];
        if (px == Pixel::Unknown) ++unknown_[c];
        if (slow(px) && !blocking(px)) ++slow_count_[c][static_cast<int>(px) - static_cast<int>(Pixel::Trees)];
      }
  }

  double free_share(CellId c) const {
    const double hexagon = 1.5 * std::numbers::sqrt3 * R_ * R_;
    return free_[c] * r_.resolution * r_.resolution / hexagon;
  }

  void test_cores() {
    passable_.assign(static_cast<std::size_t>(map_.cell_count()), 0);
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      const Eigen::Vector2d centre = grid_.centre(map_.offset(c));
      passable_[c] = in_bounds(centre) && free_share(c) >= o_.free_fraction && drivable(centre, centre, kCore * R_);
    }
  }

  // Two passable neighbours need a lane between their centres a robot can drive; the grid has no walls
  // between cells, so where the lane is blocked the cell of the two with less free ground is blocked too
  // (the higher id on a tie), until every lane between passable cells is drivable.
  void clear_lanes() {
    // A body either side, and 2% of a cell radius more, as rubble pieces keep (motion_world.cpp).
    const double half_width = body_ + 0.02 * R_;
    std::array<CellId, 6> nb{};
    for (bool changed = true; changed;) {
      changed = false;
      for (CellId c = 0; c < map_.cell_count(); ++c) {
        if (!passable_[c]) continue;
        const int k = map_.neighbours(c, nb);
        for (int i = 0; i < k && passable_[c]; ++i) {
          const CellId n = nb[i];
          if (n < c || !passable_[n]) continue;
          if (drivable(grid_.centre(map_.offset(c)), grid_.centre(map_.offset(n)), half_width)) continue;
          const CellId lost = free_[n] <= free_[c] ? n : c;
          passable_[lost] = 0;
          ++out_.lane_cells;
          changed = true;
        }
      }
    }
  }

  void keep_largest_part() {
    const Parts parts = connected_parts(map_, passable_);
    if (parts.largest < 0)
      throw ImportError(path_ + ": error: no cell is passable at --cell " + fixed(o_.cell, 3) +
                        " m: none has a free core (a disk of 0.6 cell radii about its centre) and at least " +
                        fixed(o_.free_fraction, 2) + " of its hexagon free; try another --cell, or check the map's " +
                        "thresholds and --unknown");
    int cut = 0;
    for (CellId c = 0; c < map_.cell_count(); ++c)
      if (passable_[c] && parts.part[c] != parts.largest) passable_[c] = 0, ++cut;
    out_.dropped_cells = cut;
    if (cut > 0)
      out_.notes.push_back("dropped " + plural(static_cast<int>(parts.sizes.size()) - 1, "part") +
                           " cut off from the largest: " + plural(cut, "cell") + ", now blocked");
    for (CellId c = 0; c < map_.cell_count(); ++c) map_.set_blocked(c, !passable_[c]);
  }

  void write_terrain() {
    out_.legend.push_back({'.', false, o_.explore_min, o_.explore_max, "free ground"});
    out_.legend.push_back({'#', true, 0, 0, "occupied, unknown or cut off"});
    const int slow_min = o_.explore_min * o_.slow_factor, slow_max = o_.explore_max * o_.slow_factor;
    static const char kSlow[3] = {'t', 's', 'w'};
    static const char* kSlowName[3] = {"trees", "swamp", "water"};
    std::array<bool, 3> used{};
    std::vector<char> symbol(static_cast<std::size_t>(map_.cell_count()), '#');
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      if (!passable_[c]) {
        ++out_.blocked_cells;
        continue;
      }
      ++out_.free_cells;
      symbol[c] = '.';
      // A cell is slow when MovingAI's slow classes hold at least half its free ground: the most common.
      const auto& s = slow_count_[c];
      const int k = static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
      if (2 * (s[0] + s[1] + s[2]) >= free_[c] && s[k] > 0) symbol[c] = kSlow[k], used[k] = true;
    }
    for (int k = 0; k < 3; ++k)
      if (used[k])
        out_.legend.push_back({kSlow[k], false, slow_min, slow_max,
                               std::string(kSlowName[k]) + ", " + std::to_string(o_.slow_factor) +
                                   " times as slow to explore"});
    for (int row = 0; row < map_.height(); ++row) {
      std::string line;
      for (int col = 0; col < map_.width(); ++col) line += symbol[map_.id({col, row})];
      out_.rows.push_back(std::move(line));
    }
  }

  // The blocking pixels whose centre lies in a passable cell, as boxes of the motion level's world: runs
  // along each pixel row, a run grown downwards while the rows below repeat it.
  void write_obstacles() {
    if (scale_ < 1) {
      for (const ScaledKey& k : kScaled) out_.motion_keys.emplace_back(k.key, k.at_validated_size * scale_);
      out_.notes.push_back("cells of " + fixed(R_, 3) + " m radius: the motion level's bodies, speeds and sensor " +
                           "range scaled by " + fixed(scale_, 3) + " from those validated on 1 m cells");
    }
    auto obstacle = [&](int col, int row) {
      const Eigen::Vector2d p = pixel_centre(col, row);
      if (!in_bounds(p) || !blocking(r_.at(col, row))) return false;
      const Offset o = grid_.cell_at(p);
      return map_.contains(o) && passable_[map_.id(o)] != 0;
    };
    struct Open {
      int first_row, last_row;
    };
    std::map<std::pair<int, int>, Open> open;  // (first col, last col) -> rows so far
    auto close = [&](const std::pair<int, int>& cols, const Open& rows) {
      const Eigen::Vector2d top_left(r_.origin_x + cols.first * r_.resolution,
                                     r_.origin_y + (r_.height - rows.first_row) * r_.resolution);
      const Eigen::Vector2d bottom_right(r_.origin_x + (cols.second + 1) * r_.resolution,
                                         r_.origin_y + (r_.height - rows.last_row - 1) * r_.resolution);
      // The layout's y grows southwards: the map's top edge is the box's smaller y.
      const Eigen::Vector2d a = grid_.to_layout(top_left), b = grid_.to_layout(bottom_right);
      out_.obstacles.push_back({a.x(), a.y(), b.x(), b.y()});
    };
    for (int row = 0; row <= r_.height; ++row) {
      std::vector<std::pair<int, int>> runs;
      for (int col = 0; row < r_.height && col < r_.width; ++col) {
        if (!obstacle(col, row)) continue;
        int end = col;
        while (end + 1 < r_.width && obstacle(end + 1, row)) ++end;
        runs.emplace_back(col, end);
        col = end;
      }
      for (auto it = open.begin(); it != open.end();) {
        if (std::find(runs.begin(), runs.end(), it->first) != runs.end()) {
          ++it->second.last_row;
          ++it;
        } else {
          close(it->first, it->second);
          it = open.erase(it);
        }
      }
      for (const auto& run : runs) open.try_emplace(run, Open{row, row});
    }
    std::sort(out_.obstacles.begin(), out_.obstacles.end());
    if (o_.unknown == UnknownAs::Rubble)
      for (CellId c = 0; c < map_.cell_count(); ++c)
        if (passable_[c] && 2 * unknown_[c] >= std::max(1, free_[c])) out_.rubble.push_back(map_.offset(c));
  }

  // The passable cell for a point of the map: the one it lies in, else the nearest within two cells.
  CellId cell_for(const Eigen::Vector2d& p, const std::string& what) const {
    const Offset o = grid_.cell_at(p);
    if (map_.contains(o) && passable_[map_.id(o)]) return map_.id(o);
    CellId best = kNoCell;
    double best_d = 2 * o_.cell;
    for (CellId c = 0; c < map_.cell_count(); ++c) {
      if (!passable_[c]) continue;
      const double d = (grid_.centre(map_.offset(c)) - p).norm();
      if (d <= best_d && (best == kNoCell || d < best_d)) best = c, best_d = d;
    }
    if (best == kNoCell)
      throw ImportError(path_ + ": error: " + what + " (" + fixed(p.x(), 2) + ", " + fixed(p.y(), 2) +
                        ") m lies in no passable cell, nor within two cells of one");
    return best;
  }

  void place_team() {
    if (o_.robots > out_.free_cells)
      throw ImportError(path_ + ": error: " + std::to_string(o_.robots) + " robots need as many cells, and the map has " +
                        std::to_string(out_.free_cells) + " passable at --cell " + fixed(o_.cell, 3) +
                        "; use fewer robots or a smaller --cell");
    ImportedGroup team{"robot", o_.robots, {}};
    switch (o_.start) {
      case MapStart::Corner: out_.team_start = "corner"; break;
      case MapStart::Line: out_.team_start = "line"; break;
      case MapStart::Center: out_.team_start = "center"; break;
      case MapStart::Origin: team.start = around(cell_for({0.0, 0.0}, "the map's origin")); break;
      case MapStart::Pixel:
      case MapStart::Scen: {
        int col = o_.pixel_col, row = o_.pixel_row;
        std::string what = "pixel " + std::to_string(col) + "," + std::to_string(row);
        if (o_.start == MapStart::Scen) {
          const occupancy::ScenStart s = occupancy::read_scen_first_start(o_.scen);
          col = s.col, row = s.row;
          what = o_.scen + "'s first start, pixel " + std::to_string(col) + "," + std::to_string(row);
          out_.notes.push_back("the team starts around " + what + " (its map: " + s.map + ")");
          out_.files.push_back(o_.scen);
        }
        if (col < 0 || row < 0 || col >= r_.width || row >= r_.height)
          throw ImportError(path_ + ": error: " + what + " is not on the map's " + std::to_string(r_.width) + " x " +
                            std::to_string(r_.height) + " pixels");
        team.start = around(cell_for(pixel_centre(col, row), what));
        break;
      }
    }
    out_.groups.push_back(std::move(team));
  }

  // The team's cells about a start: the passable cells nearest it by path, lowest id among equals.
  std::vector<Offset> around(CellId start) const {
    const std::vector<int> d = PathFinder(map_).distances_from({start});
    std::vector<CellId> cells;  // every passable cell: the map is one connected part
    for (CellId c = 0; c < map_.cell_count(); ++c)
      if (d[c] >= 0) cells.push_back(c);
    std::stable_sort(cells.begin(), cells.end(), [&](CellId a, CellId b) { return d[a] < d[b]; });
    std::vector<Offset> out;
    for (int i = 0; i < o_.robots; ++i) out.push_back(map_.offset(cells[i]));
    return out;
  }

  Raster r_;
  MapOptions o_;
  std::string path_;
  HexOverlay grid_;
  HexMap map_;
  double R_ = 0, scale_ = 1, body_ = 0;  // the cell radius, the motion level's scale, a body with its margin
  std::vector<int> free_, unknown_;
  std::vector<std::array<int, 3>> slow_count_;
  std::vector<char> passable_;
  MapImport out_;
};

}  // namespace

MapImport import_map(const std::string& path, const MapOptions& o) {
  const MapFormat format = o.format.value_or(format_of(path));
  if (format == MapFormat::Image && !(o.resolution > 0))
    throw ImportError(path + ": error: an image needs --resolution, the metres a pixel stands for");
  if (format == MapFormat::Ros && o.resolution > 0)
    throw ImportError(path + ": error: --resolution is the ROS map file's own; leave it out");
  occupancy::Raster raster = format == MapFormat::Ros        ? occupancy::read_ros(path)
                             : format == MapFormat::MovingAi ? occupancy::read_movingai(path, o.resolution > 0 ? o.resolution : 1.0)
                                                             : occupancy::read_image(path, o.resolution);
  const MapBounds whole = extent(raster);
  if (const auto& w = o.clip)
    if (!(w->x0 < w->x1 && w->y0 < w->y1) || w->x1 <= whole.min_x || w->x0 >= whole.max_x || w->y1 <= whole.min_y ||
        w->y0 >= whole.max_y)
      throw ImportError(path + ": error: --clip is not a window X0,Y0,X1,Y1 (X0 < X1, Y0 < Y1) on the map, which spans " +
                        fixed(whole.min_x, 2) + "," + fixed(whole.min_y, 2) + " to " + fixed(whole.max_x, 2) + "," +
                        fixed(whole.max_y, 2) + " m");
  // Refused before the grid's cells are made: a too small --cell would ask for hundreds of millions.
  const HexOverlay probe(window(raster, o.clip), o.cell);
  if (probe.width() > 4096 || probe.height() > 4096)
    throw ImportError(path + ": error: at --cell " + fixed(o.cell, 3) + " the map is " + std::to_string(probe.width()) +
                      " x " + std::to_string(probe.height()) +
                      " cells, more than the 4096 a side a scenario allows; use a larger cell");
  const std::vector<std::string> files = raster.files;
  Importer importer(std::move(raster), o, path);
  MapImport out = importer.run();
  // ROS keeps a map as map.yaml in a folder of its own, which names it better than "map".
  const std::filesystem::path file(path);
  out.name = file.stem() == "map" && !file.parent_path().filename().empty() ? file.parent_path().filename().string()
                                                                            : file.stem().string();
  out.cell = o.cell;
  out.width = importer.width();
  out.height = importer.height();
  out.format = format == MapFormat::Ros ? "ROS occupancy grid" : format == MapFormat::MovingAi ? "MovingAI map" : "image";
  out.files.insert(out.files.begin(), files.begin(), files.end());
  return out;
}

}  // namespace hexswarm
