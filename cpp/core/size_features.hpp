#pragma once
// Absolute size of a region and of a region set (lever 2 of the ablation): the
// paper's features are all ratios, so they cannot tell a mug from a box of
// the same shape; these are metres and square metres.
//
//  - extents: the side lengths of the covariance OBB (obb.hpp), sorted,
//    largest first (d1 >= d2 >= d3);
//  - area: the area of the 2-D convex hull of the points projected on the
//    plane of the OBB's two largest axes (hull.hpp, the plane the report's
//    ch_ratio uses), so a region's area is that of its outline, holes
//    included;
//  - a region set: the extents of the OBB of all its points together, the
//    sum of its regions' areas and its number of regions.
//
// The size bins (for the binned predicates): centimetres on a fixed,
// roughly geometric scale, with edges 1, 2, 4, 6, 8, 12, 16, 24, 32, 48, 64 cm
// (12 bins; the last is open). Household objects (UW RGB-D) measure 5 to
// 40 cm, so steps of about 1.5x separate a mug (about 10 cm) from a cereal
// box (about 25 cm) by several bins. Areas use the squares of the same
// edges in cm², so a square region of side in bin k has its area in bin k.

#include "cloud.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace plocrl {

struct RegionSize {
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();  // metres, d1 >= d2 >= d3
  double area = 0;                                    // m²
};

struct SetSize {
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();  // of the union's OBB, metres, sorted
  double area = 0;                                    // sum of the regions' areas, m²
  std::size_t regions = 0;                            // as given (a region listed twice counts twice)
};

// Throws std::invalid_argument for fewer than 3 points or a non-finite
// point (fit_obb's contract).
RegionSize region_size(const std::vector<Point>& points);

// The area of a simple polygon given counter-clockwise (shoelace formula);
// negative for a clockwise one. 0 for fewer than 3 vertices.
double polygon_area(const std::vector<Eigen::Vector2d>& polygon);

// `parts`: one pointer per region of the set; `sizes`: their region_size,
// in the same order (a scene keeps them, so a set query does not redo its
// regions' hulls). Throws std::invalid_argument for an empty set, a null
// entry, mismatched lengths, fewer than 3 points in all, or a non-finite point.
SetSize set_size(const std::vector<const std::vector<Point>*>& parts, const std::vector<RegionSize>& sizes);
// The same, computing the regions' sizes.
SetSize set_size(const std::vector<const std::vector<Point>*>& parts);

// The size bins, smallest first: "0-1cm", "1-2cm", ..., "48-64cm", "64cm+"
// for lengths; "0-1cm2", ..., "4096cm2+" for areas.
const std::vector<std::string>& length_bin_names();
const std::vector<std::string>& area_bin_names();
// The bin index of a length in metres, resp. an area in m². A value on an
// edge goes to the bin above it. Throws std::invalid_argument for a negative
// or non-finite value.
std::size_t length_bin(double metres);
std::size_t area_bin(double square_metres);

}  // namespace plocrl
