#pragma once
// What is near a point, for the robots' sensors, without Box2D's broad phase: the static shapes are
// bucketed once, the robots every sensing step from a copy of their positions. Sensing then never
// reads the b2World, so it may run while the world steps, and it skips the dynamic tree's walk (the
// largest part of a reading in the census of docs/benchmarks.md).
#include <box2d/b2_collision.h>
#include <box2d/b2_polygon_shape.h>

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "hexswarm/engine/motion_world.hpp"

namespace hexswarm {

// Square buckets over a rectangle, at most about four per item so that clearing and walking them stays
// linear in what they hold. Points outside the rectangle fall into the nearest edge bucket.
class BucketGrid {
 public:
  BucketGrid() = default;
  BucketGrid(const Eigen::Vector2d& low, const Eigen::Vector2d& high, double size, std::size_t items);
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  int column(double x) const;
  int row(double y) const;
  int bucket(int column, int row) const { return row * columns_ + column; }
  int count() const { return columns_ * rows_; }

 private:
  Eigen::Vector2d low_ = Eigen::Vector2d::Zero();
  double size_ = 1;
  int columns_ = 1, rows_ = 1;
};

// The static obstacles as Box2D polygons in world coordinates, with their bounding boxes; per bucket,
// every shape that may lie within `range` of a point in it.
class StaticShapes {
 public:
  StaticShapes(const std::vector<Obstacle>& obstacles, double range);
  // A superset of the shapes within `range` of p, in index order.
  std::span<const std::int32_t> near(const Eigen::Vector2d& p) const;
  const b2PolygonShape& shape(std::int32_t i) const { return shapes_[i]; }
  const b2AABB& box(std::int32_t i) const { return boxes_[i]; }
  // A circle round the shape's corners (with a millimetre to spare for float rounding): a ray that
  // misses it misses the shape.
  const Eigen::Vector2d& centre(std::int32_t i) const { return centres_[i]; }
  double reach(std::int32_t i) const { return reaches_[i]; }

 private:
  std::vector<b2PolygonShape> shapes_;
  std::vector<b2AABB> boxes_;
  std::vector<Eigen::Vector2d> centres_;
  std::vector<double> reaches_;
  BucketGrid grid_;
  std::vector<std::int32_t> start_;  // per bucket, where its shapes begin in `members_` (CSR)
  std::vector<std::int32_t> members_;
};

// The robots' positions, bucketed by `reach` (the farthest centre a robot senses): every robot within
// reach of a point is in the 3 x 3 buckets around it.
class RobotBuckets {
 public:
  explicit RobotBuckets(double reach) : reach_(reach) {}
  void place(std::span<const Eigen::Vector2d> positions);
  // Calls f(id) for every robot that may be within reach of p (a superset), in a fixed order.
  template <class F>
  void near(const Eigen::Vector2d& p, F&& f) const {
    const int c = grid_.column(p.x()), r = grid_.row(p.y());
    for (int row = std::max(0, r - 1); row <= std::min(grid_.rows() - 1, r + 1); ++row)
      for (int col = std::max(0, c - 1); col <= std::min(grid_.columns() - 1, c + 1); ++col)
        for (std::int32_t i = head_[grid_.bucket(col, row)]; i >= 0; i = next_[i]) f(static_cast<RobotId>(i));
  }

 private:
  double reach_;
  BucketGrid grid_;
  std::vector<std::int32_t> head_;  // per bucket, its robot with the highest id; -1 when empty
  std::vector<std::int32_t> next_;  // per robot, the next lower id in its bucket
};

}  // namespace hexswarm
