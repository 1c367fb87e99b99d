#include "hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace plocrl {

namespace {

using Vec2 = Eigen::Vector2d;

// Twice the signed area of triangle (o, a, b): > 0 when o -> a -> b turns left.
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// A function object, not a function: std::sort inlines it (through a
// function pointer every comparison is a call, a quarter of a hull's time).
struct LexicographicLess {
  bool operator()(const Vec2& a, const Vec2& b) const { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); }
};

}  // namespace

std::vector<Vec2> convex_hull_2d(std::vector<Vec2> points) {
  for (const Vec2& p : points)
    if (!p.allFinite()) throw std::invalid_argument("convex_hull_2d: non-finite point");
  std::sort(points.begin(), points.end(), LexicographicLess());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const std::size_t n = points.size();
  if (n < 3) return points;

  // Lower chain left to right, then upper chain right to left; popping on
  // cross <= 0 removes right turns and collinear middle points alike.
  std::vector<Vec2> hull(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = n - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;         // all collinear: the two end points
}

double hull_diameter(const std::vector<Vec2>& hull) {
  const std::size_t n = hull.size();
  if (n < 2) return 0.0;
  if (n == 2) return (hull[0] - hull[1]).norm();
  // For each edge (i, i+1), advance j to the vertex farthest from its line;
  // every antipodal pair is met once the edges have gone round.
  double best = 0.0;
  std::size_t j = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i1 = (i + 1) % n;
    while (cross(hull[i], hull[i1], hull[(j + 1) % n]) > cross(hull[i], hull[i1], hull[j])) j = (j + 1) % n;
    best = std::max({best, (hull[i] - hull[j]).norm(), (hull[i1] - hull[j]).norm()});
  }
  return best;
}

double hull_width(const std::vector<Vec2>& hull) {
  const std::size_t n = hull.size();
  if (n < 3) return 0.0;
  // The minimum-width strip has one side flush with a hull edge; the other
  // side passes through the vertex farthest from that edge's line.
  double best = std::numeric_limits<double>::infinity();
  std::size_t j = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i1 = (i + 1) % n;
    while (cross(hull[i], hull[i1], hull[(j + 1) % n]) > cross(hull[i], hull[i1], hull[j])) j = (j + 1) % n;
    const double length = (hull[i1] - hull[i]).norm();
    if (length > 0) best = std::min(best, cross(hull[i], hull[i1], hull[j]) / length);
  }
  return std::isfinite(best) ? best : 0.0;
}

RegionHull region_hull(const std::vector<Point>& points, const OrientedBox& box) {
  if (points.size() < 3)
    throw std::invalid_argument("region_hull: needs at least 3 points, got " + std::to_string(points.size()));
  const Eigen::Vector3d centre = box.centre.cast<double>();
  const Eigen::Vector3d u = box.axes.col(0).cast<double>();
  const Eigen::Vector3d v = box.axes.col(1).cast<double>();
  std::vector<Vec2> flat;
  flat.reserve(points.size());
  for (const Point& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("region_hull: non-finite point");
    const Eigen::Vector3d d = p.cast<double>() - centre;
    flat.emplace_back(d.dot(u), d.dot(v));
  }
  RegionHull out;
  out.points2d = convex_hull_2d(std::move(flat));
  out.points3d.reserve(out.points2d.size());
  for (const Vec2& q : out.points2d) out.points3d.push_back((centre + q.x() * u + q.y() * v).cast<float>());
  out.diameter = hull_diameter(out.points2d);
  out.width = hull_width(out.points2d);
  return out;
}

}  // namespace plocrl
