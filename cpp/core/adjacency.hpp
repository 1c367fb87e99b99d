#pragma once
// Which regions of a frame touch (ours; the report has no contact
// relation). Two regions are adjacent where they share a boundary on the
// organized grid and are close in depth there, so that a box's faces touch
// each other and the table, but a box and the wall seen behind it across a
// depth jump do not.
//
// A contact: a boundary pixel p of region a (a pixel with an 8-neighbour
// outside a) that has a pixel q of region b within reach, max(|dcol|,
// |drow|) = k <= gap + 1, with a depth close to its own:
//
//     |z(p) - z(q)| <= max_slope * lateral + noise_at_1m * z(p)^2,
//
// lateral the distance between p and q's ray at p's depth, |xy(p) -
// xy(q) z(p) / z(q)|. The first term lets the surface between p and q be
// inclined up to atan(max_slope) from facing the camera (lateral is the
// two pixels' grid distance times z / f, so the test needs no camera
// model); the second is the sensor's depth step, which grows with the
// square of the distance for Kinect-class cameras (2.9 mm at 1 m,
// sensor_noise.hpp). The gap is there because region growing leaves seams
// of unassigned pixels where the normals blur across a crease. Two regions
// are adjacent when they have at least min_contacts contacts, so that a
// stray pixel does not make a relation.
//
// Each side of a contact also gets the mean of its region's points near
// the shared edge: those reached from its contact pixels through the
// region's own pixels (8-neighbours) in at most `band` steps. That is
// where the two surfaces meet, so convexity.hpp judges the edge by it, not
// by the whole regions' masses: a table runs in front of and behind the
// box standing on it, but next to the box's bottom edge the camera sees
// only the part in front.

#include "cloud.hpp"

#include <cstddef>
#include <vector>

namespace plocrl {

struct AdjacencyParams {
  int gap = 2;               // unassigned pixels allowed between the two regions (reach gap + 1)
  double max_slope = 4.0;    // up to 76 degrees from facing the camera
  double noise_at_1m = 0.006;  // metres at 1 m: about two depth steps
  std::size_t min_contacts = 5;
  int band = 12;             // pixels: about 2 cm at 1 m on a Kinect, well past a crease's blur
};

struct RegionContact {
  int a = 0, b = 0;          // 0-based region indices, a < b
  std::size_t contacts = 0;  // boundary pixels of a touching b plus those of b touching a
  Point near_a = Point::Zero(), near_b = Point::Zero();  // mean points of a, b near the edge (camera frame, metres)
};

// The label grid of a segmentation: per grid point, the index of the region
// holding it, or -1. Throws std::invalid_argument for an index outside the
// grid or a point listed in two regions.
std::vector<int> label_grid(std::size_t grid_size, const std::vector<std::vector<int>>& region_indices);

// Every pair of regions with at least one contact, sorted by (a, b);
// adjacent(contact, params) tells which are adjacent. labels: as
// label_grid, one per point of cloud; a labelled point must be valid.
// Throws std::invalid_argument for a label grid of another size, a label
// below -1, a labelled point without a reading, gap < 0, max_slope < 0 or
// noise_at_1m < 0 or band < 0.
std::vector<RegionContact> region_contacts(const OrganizedCloud& cloud, const std::vector<int>& labels,
                                           const AdjacencyParams& params = AdjacencyParams());

inline bool adjacent(const RegionContact& c, const AdjacencyParams& params = AdjacencyParams()) {
  return c.contacts >= params.min_contacts;
}

}  // namespace plocrl
