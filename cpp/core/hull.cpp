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

std::vector<Vec2> monotone_chain(std::vector<Vec2> points) {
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

std::vector<Vec2> drop_interior_points(std::vector<Vec2> points) {
  if (points.size() < kInteriorFilterMinPoints) return points;
  // The extremes along x, y, x + y and x - y, counter-clockwise from the
  // leftmost (directions at 180, 225, 270, 315, 0, 45, 90, 135 degrees):
  // the corners of a convex polygon inside the hull. One pass.
  double key[8];
  std::size_t at[8] = {};
  auto keys = [](const Vec2& p, double* k) {
    k[0] = -p.x(); k[1] = -(p.x() + p.y()); k[2] = -p.y(); k[3] = p.x() - p.y();
    k[4] = p.x();  k[5] = p.x() + p.y();    k[6] = p.y();  k[7] = p.y() - p.x();
  };
  keys(points[0], key);
  for (std::size_t i = 1; i < points.size(); ++i) {
    double k[8];
    keys(points[i], k);
    for (int d = 0; d < 8; ++d)
      if (k[d] > key[d]) key[d] = k[d], at[d] = i;
  }
  std::vector<Vec2> corners;
  for (std::size_t i : at)
    if (corners.empty() || points[i] != corners.back()) corners.push_back(points[i]);
  while (corners.size() > 1 && corners.back() == corners.front()) corners.pop_back();
  if (corners.size() < 3) return points;

  // Strictly inside by a margin far above the rounding of the edge test, so that
  // a point kept or dropped here is never one the chain would decide by a
  // rounding: the chain's result on what is left is bit for bit its result
  // on all the points (Hull/InteriorFilterKeepsTheChainsResult).
  double span = 0;
  for (const Vec2& c : corners) span = std::max({span, std::abs(c.x() - corners[0].x()), std::abs(c.y() - corners[0].y())});
  const double margin = 1e-9 * span * span;
  // Edge i as cross(a, b, p) = ex * y - ey * x - (ex * a.y - ey * a.x),
  // coordinates taken from the first corner, so that the products' rounding
  // stays in proportion to the span wherever the points lie.
  struct Edge {
    double ex, ey, bound;
  };
  Edge edges[8];
  const std::size_t m = corners.size();
  const Vec2 origin = corners[0];
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 a = corners[i] - origin;
    const Vec2 b = corners[(i + 1) % m] - origin;
    const double ex = b.x() - a.x(), ey = b.y() - a.y();
    edges[i] = {ex, ey, ex * a.y() - ey * a.x() + margin};
  }
  auto inside = [&](const Vec2& p) {
    const double x = p.x() - origin.x(), y = p.y() - origin.y();
    for (std::size_t i = 0; i < m; ++i)
      if (edges[i].ex * y - edges[i].ey * x <= edges[i].bound) return false;
    return true;
  };
  points.erase(std::remove_if(points.begin(), points.end(), inside), points.end());
  return points;
}

std::vector<Vec2> convex_hull_2d(std::vector<Vec2> points) {
  for (const Vec2& p : points)
    if (!p.allFinite()) throw std::invalid_argument("convex_hull_2d: non-finite point");
  return monotone_chain(drop_interior_points(std::move(points)));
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

std::vector<Vec2> obb_plane_points(const std::vector<Point>& points, const OrientedBox& box) {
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
  return flat;
}

RegionHull region_hull(const std::vector<Point>& points, const OrientedBox& box) {
  if (points.size() < 3)
    throw std::invalid_argument("region_hull: needs at least 3 points, got " + std::to_string(points.size()));
  const Eigen::Vector3d centre = box.centre.cast<double>();
  const Eigen::Vector3d u = box.axes.col(0).cast<double>();
  const Eigen::Vector3d v = box.axes.col(1).cast<double>();
  RegionHull out;
  out.points2d = convex_hull_2d(obb_plane_points(points, box));
  out.points3d.reserve(out.points2d.size());
  for (const Vec2& q : out.points2d) out.points3d.push_back((centre + q.x() * u + q.y() * v).cast<float>());
  out.diameter = hull_diameter(out.points2d);
  out.width = hull_width(out.points2d);
  return out;
}

}  // namespace plocrl
