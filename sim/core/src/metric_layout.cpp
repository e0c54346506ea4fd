#include "hexswarm/core/metric_layout.hpp"

#include <cmath>
#include <numbers>

namespace hexswarm {
namespace {

constexpr double kSqrt3 = std::numbers::sqrt3;
constexpr double kPi = std::numbers::pi;

}  // namespace

Eigen::Vector2d MetricLayout::centre(Offset o) const {
  return {r_ * kSqrt3 * (o.col + 0.5 * (o.row & 1)), r_ * 1.5 * o.row};
}

Offset MetricLayout::cell_at(const Eigen::Vector2d& p) const {
  // Fractional axial coordinates of a pointy-top layout, rounded in cube coordinates.
  const double q = (kSqrt3 / 3 * p.x() - p.y() / 3) / r_;
  const double r = (2.0 / 3 * p.y()) / r_;
  const double s = -q - r;
  double rq = std::round(q), rr = std::round(r);
  const double rs = std::round(s);
  const double dq = std::abs(rq - q), dr = std::abs(rr - r), ds = std::abs(rs - s);
  if (dq > dr && dq > ds)
    rq = -rr - rs;
  else if (dr > ds)
    rr = -rq - rs;
  return to_offset({static_cast<int>(rq), static_cast<int>(rr)});
}

std::array<Eigen::Vector2d, 6> MetricLayout::corners(Offset o) const {
  std::array<Eigen::Vector2d, 6> out;
  const Eigen::Vector2d c = centre(o);
  for (int i = 0; i < 6; ++i) {
    const double a = kPi / 2 + kPi / 3 * i;
    out[i] = c + r_ * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  return out;
}

}  // namespace hexswarm
