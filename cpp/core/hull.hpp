#pragma once
// Region boundary (report 4.1.2): the 2-D convex hull of a region projected
// onto the plane of its OBB's two largest axes, with the hull's diameter
// (farthest pair of points) and width (smallest distance between two
// parallel lines enclosing it), found by rotating calipers (Shamos 1978;
// the report used Schneider and Eberly's code, we use our own).
//
// The hull is our own Andrew's monotone chain rather than cv::convexHull:
// it is a few lines, works on doubles (cv::convexHull takes only int or
// 32-bit float points) and its collinear and duplicate handling is fixed and
// tested here, as the report's Andrew variant needs.

#include "cloud.hpp"
#include "obb.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace plocrl {

// Convex hull by Andrew's monotone chain, O(n log n). Returns the hull's
// vertices counter-clockwise (x right, y up), starting at the
// lexicographically smallest (x, then y) point, without repeating it at the
// end. Duplicate points and points on an edge (collinear) are dropped, so
// consecutive edges always turn left. Degenerate outcomes: no points -> empty;
// all points equal -> that one point; all collinear -> the two end points.
// Throws std::invalid_argument for a non-finite point.
// Points strictly inside the polygon of the extreme points are dropped first
// (Akl and Toussaint 1978): a region's hull has some tens of vertices among
// thousands of points, so the sort sees a few percent of them.
std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> points);

// The two steps of convex_hull_2d, for its tests: the chain alone (sort and
// scan all the points), and the interior filter (the points it keeps, in
// their order; all of them below kInteriorFilterMinPoints).
std::vector<Eigen::Vector2d> monotone_chain(std::vector<Eigen::Vector2d> points);
std::vector<Eigen::Vector2d> drop_interior_points(std::vector<Eigen::Vector2d> points);
constexpr std::size_t kInteriorFilterMinPoints = 64;

// Largest distance between two hull vertices (rotating calipers, O(h)).
// Precondition: `hull` is as returned by convex_hull_2d. 0 for 0 or 1 vertex.
double hull_diameter(const std::vector<Eigen::Vector2d>& hull);

// Smallest distance between two parallel lines that enclose the hull
// (rotating calipers over its edges, O(h)). Precondition as hull_diameter.
// 0 for fewer than 3 vertices (a segment or point has no width).
double hull_width(const std::vector<Eigen::Vector2d>& hull);

struct RegionHull {
  // Hull vertices in the 2-D frame of the plane: x along the OBB's axis 0,
  // y along its axis 1, origin at the OBB's centre (metres).
  std::vector<Eigen::Vector2d> points2d;
  // The same vertices back in 3-D: on the plane through the OBB's centre
  // spanned by its two largest axes, in the same order.
  std::vector<Point> points3d;
  double diameter = 0;  // metres
  double width = 0;     // metres
};

// The points in the 2-D frame of the plane of the OBB's two largest axes
// through its centre (x along axis 0, y along axis 1, metres), as
// region_hull projects them. Throws std::invalid_argument for a
// non-finite point.
std::vector<Eigen::Vector2d> obb_plane_points(const std::vector<Point>& points, const OrientedBox& box);

// Projects the points onto the plane of the OBB's two largest axes through
// its centre (report 4.1.2), takes the 2-D hull and maps its
// vertices back to 3-D. `box` should be fit_obb(points). Throws
// std::invalid_argument for fewer than 3 points or a non-finite point.
RegionHull region_hull(const std::vector<Point>& points, const OrientedBox& box);

}  // namespace plocrl
