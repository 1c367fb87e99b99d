#pragma once
// Whether the edge between two adjacent planar regions is convex (the
// outside edge of a box) or concave (the inside corner of a stair step, a
// desk against a wall), from their masses (mean points) and normals. Ours;
// the report has no such relation.
//
// Each region's normal is turned toward the camera (the side it shows; the
// camera is the origin). The elevation of b seen from a is the angle, in
// degrees, of the direction from a's mass to b's mass above a's plane:
//
//     elevation(a, b) = asin(n_a . (m_b - m_a) / |m_b - m_a|),
//
// negative when b lies behind a's plane. The edge is convex when each
// region lies behind the other's plane, elevation(a, b) < -margin and
// elevation(b, a) < -margin, and concave when each lies in front of the
// other's, both > margin. The sum test of local convexity (Stein et al.,
// CVPR 2014: convex when (n_a - n_b) . (m_a - m_b) > 0) decides every
// pair; requiring both signs instead answers `neither` when the two views
// disagree (a region that runs past the other's plane, as a table under a
// box's front face does), which is fewer answers but sure ones: a learner
// takes a wrong convex literal as noise. Planes within parallel_deg of
// each other (angle between the turned normals) are neither: a crease
// that shallow is within the segmentation's own angle threshold.

#include <Eigen/Core>

namespace plocrl {

enum class EdgeKind { convex, concave, neither };
const char* edge_kind_name(EdgeKind kind);  // "convex", "concave", "neither"

struct ConvexityParams {
  double parallel_deg = 15;  // the angle bin '0 ± 15' that angle/3 calls parallel
  double margin_deg = 3;     // elevations within this of 0 decide nothing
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
