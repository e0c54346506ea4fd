#pragma once
// The hex map laid out in metres (the motion level's world, and maps imported from metric sources).
#include <Eigen/Core>
#include <array>

#include "hexswarm/core/hex.hpp"

namespace hexswarm {

// Cell centres in metres: cell (0, 0) at the origin, x east along a row, y growing with the row number.
class MetricLayout {
 public:
  explicit MetricLayout(double cell_radius) : r_(cell_radius) {}
  Eigen::Vector2d centre(Offset o) const;
  // The hexagon a point lies in (the nearest centre); may be outside any map.
  Offset cell_at(const Eigen::Vector2d& p) const;
  // The six corners of a cell, counter-clockwise from the one pointing to +y.
  std::array<Eigen::Vector2d, 6> corners(Offset o) const;
  double cell_radius() const { return r_; }

 private:
  double r_;
};

}  // namespace hexswarm
