#include "proximity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexswarm {

BucketGrid::BucketGrid(const Eigen::Vector2d& low, const Eigen::Vector2d& high, double size, std::size_t items)
    : low_(low) {
  const Eigen::Vector2d extent = (high - low).cwiseMax(0.0);
  // Buckets no smaller than `size`, and no more than about four per item (a few robots spread over a
  // large map, or strung along one row of it, must not cost a large grid every step).
  const double most = 4.0 * static_cast<double>(items) + 64.0;
  size_ = std::max({size, std::sqrt(extent.x() * extent.y() / most), 1e-6});
  while ((std::floor(extent.x() / size_) + 1) * (std::floor(extent.y() / size_) + 1) > 2 * most) size_ *= 1.5;
  columns_ = static_cast<int>(extent.x() / size_) + 1;
  rows_ = static_cast<int>(extent.y() / size_) + 1;
}

int BucketGrid::column(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - low_.x()) / size_)), 0, columns_ - 1);
}

int BucketGrid::row(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - low_.y()) / size_)), 0, rows_ - 1);
}

StaticShapes::StaticShapes(const std::vector<Obstacle>& obstacles, double range) {
  const b2Transform identity(b2Vec2(0, 0), b2Rot(0));
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const Obstacle& o : obstacles) {
    std::vector<b2Vec2> pts;
    for (const auto& c : o.corners) pts.push_back(b2Vec2(static_cast<float>(c.x()), static_cast<float>(c.y())));
    b2PolygonShape shape;
    shape.Set(pts.data(), static_cast<int32>(pts.size()));
    b2AABB box;
    shape.ComputeAABB(&box, identity, 0);
    shapes_.push_back(shape);
    boxes_.push_back(box);
    const Eigen::Vector2d centre(shape.m_centroid.x, shape.m_centroid.y);
    double reach = 0;
    for (int k = 0; k < shape.m_count; ++k)
      reach = std::max(reach, (Eigen::Vector2d(shape.m_vertices[k].x, shape.m_vertices[k].y) - centre).norm());
    centres_.push_back(centre);
    reaches_.push_back(reach + 1e-3);
    low = low.cwiseMin(Eigen::Vector2d(box.lowerBound.x, box.lowerBound.y) - Eigen::Vector2d::Constant(range));
    high = high.cwiseMax(Eigen::Vector2d(box.upperBound.x, box.upperBound.y) + Eigen::Vector2d::Constant(range));
  }
  if (shapes_.empty()) low = high = Eigen::Vector2d::Zero();
  grid_ = BucketGrid(low, high, range, shapes_.size());
  // Each shape goes into every bucket its box, grown by the range, overlaps: counted, then placed.
  start_.assign(static_cast<std::size_t>(grid_.count()) + 1, 0);
  const auto for_buckets = [&](std::size_t i, auto&& f) {
    const b2AABB& b = boxes_[i];
    for (int row = grid_.row(b.lowerBound.y - range); row <= grid_.row(b.upperBound.y + range); ++row)
      for (int col = grid_.column(b.lowerBound.x - range); col <= grid_.column(b.upperBound.x + range); ++col)
        f(grid_.bucket(col, row));
  };
  for (std::size_t i = 0; i < shapes_.size(); ++i) for_buckets(i, [&](int k) { ++start_[k + 1]; });
  for (int k = 0; k < grid_.count(); ++k) start_[k + 1] += start_[k];
  members_.resize(static_cast<std::size_t>(start_.back()));
  std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < shapes_.size(); ++i)
    for_buckets(i, [&](int k) { members_[fill[k]++] = static_cast<std::int32_t>(i); });
}

std::span<const std::int32_t> StaticShapes::near(const Eigen::Vector2d& p) const {
  const int k = grid_.bucket(grid_.column(p.x()), grid_.row(p.y()));
  return {members_.data() + start_[k], members_.data() + start_[k + 1]};
}

void RobotBuckets::place(std::span<const Eigen::Vector2d> positions) {
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const Eigen::Vector2d& p : positions) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  if (positions.empty()) low = high = Eigen::Vector2d::Zero();
  grid_ = BucketGrid(low, high, reach_, positions.size());
  head_.assign(static_cast<std::size_t>(grid_.count()), -1);
  next_.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    std::int32_t& head = head_[grid_.bucket(grid_.column(positions[i].x()), grid_.row(positions[i].y()))];
    next_[i] = head;
    head = static_cast<std::int32_t>(i);
  }
}

}  // namespace hexswarm
