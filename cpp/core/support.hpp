#pragma once
// Object, support and background apart without masks (ours: the ablation's
// lever 1). A single-object crop or a table-top frame holds, beside the
// object's regions, the plane it stands on (the table: "support") and far
// planes behind it (a wall, the room: "background"). This finds both from
// the regions' geometry alone, so that the learner can drop them from an
// example's region set or relate the object's regions to them.
//
// Frame: the camera's optical frame (cloud.hpp: x right, y down, z
// forward, metres). Gravity is unknown; the camera is only assumed to be
// roughly upright (image up is roughly world up), so a support normal lies
// within max_tilt_deg of -y. The support plane itself is measured (a
// least-squares fit of its points), not assumed.
//
// The rule, in order:
//  1. Support candidates: regions with at least min_support_points points
//     whose normal, turned toward the camera (the side the camera sees: a
//     support is seen from above), is within max_tilt_deg of -y.
//  2. For each candidate: fit its plane, gather the regions coplanar with
//     it (the table is often cut into several regions), take the
//     footprint of those on the plane (their 2-D bounding rectangle in
//     plane coordinates, grown by footprint_margin). Count the other
//     regions' points over the footprint that lie clearly above the plane
//     (height in (contact_tolerance, max_object_height]) and those that
//     lie clearly below it (height in [-max_object_height,
//     -contact_tolerance): what is farther is another level of the room,
//     such as the floor under a desk). The candidate
//     lies under the other regions if the points above are at least
//     min_above_points and at least above_below_ratio times those below.
//     A box's top or a ball's cap fails here: the rest of its object is
//     under it.
//  3. The support is the largest candidate (most points) that lies under
//     the other regions; its coplanar regions are support too.
//  4. Background: of the regions left, the object's core is the one with
//     the most points in the middle third of the scene's view (the
//     bounding rectangle of all points' image directions x/z, y/z: a
//     crop is centred on its object). From the core's median depth, the
//     object's depth interval grows through the depth histogram of the
//     regions left (1 cm bins) until depth_gap metres without points. A
//     region whose median depth lies beyond the interval's far end is
//     background if it reaches the view's border (the outer border_band
//     of the rectangle) or leaves the object's outline (the image
//     rectangle of the regions within the interval): a depth
//     discontinuity separates it from the object, and it shows around
//     the object. A deeper region inside the outline and away from the
//     border is the object's inside (a trash box's floor seen over its
//     rim) and stays object.
//  5. Every other region is object.

#include "cloud.hpp"
#include "region.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace plocrl {

// A region as the classifier reads it: its points (not copied) and its
// normal (any sign; it is turned to point up).
struct RegionView {
  const Point* points = nullptr;
  std::size_t count = 0;
  Point normal = Point::Zero();
};

enum class RegionRole : std::uint8_t { object, support, background };
const char* role_name(RegionRole role);

// Thresholds; each default's reason is given beside it.
struct SupportParams {
  // Measured: with a 75 degree bound, the tables found in the uw-objects
  // crops (every 5th frame) lie 15-35 degrees from -y, the OSD tables
  // 34-42, the table_1 desk 15-49 over its 125 frames (51 in frame 84,
  // which this bound misses). Under 60, small blobs under six ball crops
  // at 46-54 degrees come in (looked at: the ball's stand, not the table,
  // which lies at 20-30 degrees in the same videos); the mug facets at
  // 62-65 come in under 75. 50 is the trade: every crop table and every
  // table_1 desk but one.
  double max_tilt_deg = 50;
  // The fitted plane's normal may differ from the region's mean normal;
  // so is the region growing's angle threshold (segment.hpp: 20 degrees).
  double coplanar_angle_deg = 20;
  // A table region cut off by an object is the same plane within the
  // Kinect's depth noise at 1-1.5 m (about 3-7 mm, Khoshelham & Elberink
  // 2012) plus the fit's error over a metre of table at 0.5 degrees: 1.5 cm.
  double coplanar_distance = 0.015;
  // Points this far below the plane still stand on it: noise of the plane
  // and of the object's lowest points, twice coplanar_distance's noise.
  double contact_tolerance = 0.02;
  // The tallest household object of the datasets (cereal box, trash box)
  // is about 0.35 m; 0.6 m keeps a table's objects and leaves out a wall
  // far above it and, in a room, the desk seen from the floor's plane.
  double max_object_height = 0.6;
  // A crop shows the table only in front of and beside the object (it
  // hides the table under itself and often behind); 10 cm lets an
  // object of the datasets' size (5-30 cm) stand on the visible part.
  double footprint_margin = 0.10;
  // The smallest support: one region's worth of points (min_region_size
  // for the crops is 10 * 10/3.5 = 28) ...
  std::size_t min_support_points = 30;
  // ... and at least this share of the scene's points. The smallest table
  // patches seen below an object in a crop hold 30-60 of 2000-4000 points
  // (water_bottle_3_1_39, spray_1_2_15, looked at); 1.5 % finds them while
  // a facet of a curved object, which fails step 2 anyway, rarely reaches
  // it. Measured on every 5th uw-objects crop: with 3 % instead, the
  // table was found in 89 % of the water_bottle crops (now 100 %) and 79 %
  // of the cereal_box ones (now 88 %); 14 of the 24 supports this adds
  // were looked at: tables, and on two ball crops the ball's stand.
  double min_support_fraction = 0.015;
  // Points above a candidate needed to call it a support: one small
  // region's worth (min_region_size for the crops is 10 * 10/3.5 = 28).
  std::size_t min_above_points = 30;
  // "Under the other regions": clearly more of them above than below. 3
  // leaves room for a table edge's or a far plane's points below the
  // footprint, while a facet of a curved object, with about as much of
  // it on each side, fails.
  double above_below_ratio = 3;
  // Depth without points between an object and what is behind it: the
  // Kinect's depth step at 1.5 m is about 1 cm and its noise a few mm, so
  // 5 cm empty is a real gap, not missing readings (objects' own faces
  // are continuous in depth).
  double depth_gap = 0.05;
  // A crop is cut close around its object, so what shows behind it
  // reaches the crop's edge; a deeper region inside the object's outline
  // is the object's inside (trash_box_2_1_55). 5 % of the view on each
  // side: a few pixels of a crop, more than the ragged edge of a region.
  double border_band = 0.05;
};

struct SupportScene {
  std::vector<RegionRole> roles;  // one per region, in input order
  bool has_support = false;
  // The support plane: up . p + offset = 0, up a unit normal pointing to
  // the object's side (against the camera's y). Zero without support.
  Point up = Point::Zero();
  double offset = 0;
  int support_seed = -1;  // the candidate region the plane was fitted to
  // Per region: the height above the support plane (metres, signed) of
  // its mass and of its lowest points (the 2nd percentile of its points'
  // heights, so that one stray point does not count). NaN without support.
  std::vector<double> mass_height, base_height;
  // The object's depth interval (step 4), metres; NaN if no region is left.
  double object_near = 0, object_far = 0;
  int core = -1;  // the object's core region (step 4), -1 if none

  std::size_t count(RegionRole role) const;
};

// Throws std::invalid_argument for a null points pointer with a count.
SupportScene classify_support(const std::vector<RegionView>& regions, const SupportParams& params = SupportParams());

// The regions of a segmented cloud (indices into cloud.points).
SupportScene classify_support(const OrganizedCloud& cloud, const std::vector<Region>& regions,
                              const SupportParams& params = SupportParams());

}  // namespace plocrl
