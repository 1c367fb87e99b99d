#pragma once
// Whether the edge between two adjacent planar regions is convex (the
// outside edge of a box) or concave (the inside corner of a stair step, a
// desk against a wall), from a point of each region ("mass": the foreign
// library passes each region's mean point next to the edge, adjacency.hpp)
// and their normals. Ours; the report has no such relation.
//
// Each region's normal is turned toward the camera (the side it shows; the
// camera is the origin). The elevation of b seen from a is the angle, in
// degrees, of the direction from a's mass to b's mass above a's plane:
//
//     elevation(a, b) = asin(n_a . (m_b - m_a) / |m_b - m_a|),
//
// negative when b lies behind a's plane. Two tests are common: each
// region behind the other's plane (both elevations negative), and the sum
// test of local convexity (Stein et al., CVPR 2014: convex when (n_a -
// n_b) . (m_a - m_b) > 0, about the sum of the two elevations being
// negative). Ours sits between them:
//
//   convex:  elevation(a, b) < margin, elevation(b, a) < margin and their
//            sum < -2 margin;
//   concave: both > -margin and their sum > 2 margin;
//   neither: otherwise, and for planes within parallel_deg of each other
//            (angle between the turned normals).
//
// Both-negative misses the narrow strips that segmentation leaves along a
// crease (normals blur across it): a strip lies on the edge of the face
// beside it, so the face sees it at an elevation near 0 (measured on the
// crop cereal_box_1_1_105, the box's vertical edge: from a face to a strip
// -0.5 to -1.5 degrees by whole masses, -2.4 to -10 by the points next to
// the edge; from the strip back to the face -14 to -37). The sum alone
// decides every pair, also where the two views disagree, as whole masses
// do for a box's face on a table that runs in front of and behind it (the
// face lies above the table, the table's mass behind the face's plane:
// the sum says convex, the corner is concave). Requiring that neither
// elevation contradicts the verdict by more than the margin answers
// `neither` there: fewer answers but sure ones, as a learner takes a wrong
// convex literal as noise. A crease shallower than parallel_deg is within
// the segmentation's own angle threshold.

#include <Eigen/Core>

namespace plocrl {

enum class EdgeKind { convex, concave, neither };
const char* edge_kind_name(EdgeKind kind);  // "convex", "concave", "neither"

struct ConvexityParams {
  double parallel_deg = 15;  // the angle bin '0 ± 15' that angle/3 calls parallel
  double margin_deg = 3;     // an elevation within this of 0 neither decides nor contradicts
};

struct EdgeShape {
  EdgeKind kind = EdgeKind::neither;
  double elevation_ab = 0, elevation_ba = 0;  // degrees, -90..90
  double angle = 0;                           // between the turned normals, degrees, 0..180
};

// The turned normal of a region: n, or -n when n points away from the
// camera (n . mass > 0).
Eigen::Vector3d camera_facing(const Eigen::Vector3d& normal, const Eigen::Vector3d& mass);

// Throws std::invalid_argument for a non-finite input, a zero normal,
// masses that coincide, or negative parameters.
EdgeShape edge_shape(const Eigen::Vector3d& mass_a, const Eigen::Vector3d& normal_a, const Eigen::Vector3d& mass_b,
                     const Eigen::Vector3d& normal_b, const ConvexityParams& params = ConvexityParams());

}  // namespace plocrl
