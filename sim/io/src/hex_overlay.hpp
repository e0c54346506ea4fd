#pragma once
// The hex grid an importer lays over a map in the map's own metres (x east, y north), and the
// connected parts of what it finds passable: what every importer shares.
#include <Eigen/Core>

#include <array>
#include <vector>

#include "hexswarm/core/hex.hpp"
#include "hexswarm/core/metric_layout.hpp"

namespace hexswarm {

struct MapBounds {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};

// Cell (0, 0)'s centre lies half a cell in from the map's north-west corner (so that no centre falls
// on the outline of the map's outermost features), row 0 along the north edge, a row number growing
// southwards; there are as many columns and rows as have their first centre on the map, the hexagons
// of the last reaching past its edge. The motion level's world is the layout's (MetricLayout): cell
// (0, 0)'s centre at its origin, y growing with the row number.
class HexOverlay {
 public:
  HexOverlay(const MapBounds& bounds, double cell);
  int width() const { return width_; }
  int height() const { return height_; }
  const MapBounds& bounds() const { return bounds_; }
  const MetricLayout& layout() const { return layout_; }
  Eigen::Vector2d to_map(const Eigen::Vector2d& in_layout) const {
    return {bounds_.min_x + inset_ + in_layout.x(), bounds_.max_y - inset_ - in_layout.y()};
  }
  Eigen::Vector2d to_layout(const Eigen::Vector2d& on_map) const {
    return {on_map.x() - bounds_.min_x - inset_, bounds_.max_y - inset_ - on_map.y()};
  }
  Eigen::Vector2d centre(Offset o) const { return to_map(layout_.centre(o)); }
  std::array<Eigen::Vector2d, 6> corners(Offset o) const;
  // The cell whose hexagon holds a point of the map (its nearest centre); may be off the grid.
  Offset cell_at(const Eigen::Vector2d& on_map) const { return layout_.cell_at(to_layout(on_map)); }

 private:
  MetricLayout layout_;
  MapBounds bounds_;
  double inset_;
  int width_ = 0, height_ = 0;
};

// The connected parts of the passable cells: part[c] (-1 for a cell not passable), their sizes, and the
// largest (the first of the largest, by lowest cell; -1 when nothing is passable).
struct Parts {
  std::vector<int> part;
  std::vector<int> sizes;
  int largest = -1;
};
Parts connected_parts(const HexMap& map, const std::vector<char>& passable);

}  // namespace hexswarm
