#pragma once
// A non-relational depth descriptor of a whole frame: the
// baseline the relational learner is compared with, as the report's Table
// 7.6 compares with depth kernel descriptors. One fixed-length vector per
// frame, made of
//
//   1. a 2-D histogram of normal directions over their spherical angles
//      about the viewing direction: azimuth = atan2(n_y, n_x) in
//      theta_bins equal bins over [-180, 180) degrees, and tilt = the angle
//      between n and -z (the direction toward the camera) in tilt_bins
//      equal bins over [0, 90] degrees (a tilt past 90, seen edge-on, goes to
//      the last bin). A fraction of the frame's valid normals per bin.
//   2. a 1-D histogram of each normal's angle to the dominant plane (the
//      largest region's normal), relative_bins equal bins over [0, 180];
//      fractions again. Makes the descriptor less sensitive to the camera's
//      elevation, which changes between a class's videos. All zero when the
//      frame has no region.
//   3. the sorted OBB extents d1 >= d2 >= d3 of all valid points (metres).
//   4. the number of valid points.
//   5. per-region statistics: the number of regions, the fraction of valid
//      points inside regions, the largest region's fraction.
//   6. robust size: the 5th-95th percentile spread of the points along each
//      OBB axis (sorted, metres), which ignores the stray background points
//      that can stretch a crop's OBB; the median depth and the depth's
//      5th-95th percentile spread (metres); the sum of z^2 over the valid
//      points (m^2), proportional to the area they cover as seen by the
//      camera (a pixel at depth z covers (z / f)^2), so a size cue that,
//      unlike the point count, does not grow as the object comes closer.
//
// The binning is ours (not the paper's); the layout is given by
// descriptor_names(). Pure: the same segmentation gives the same vector.

#include "cloud.hpp"
#include "region.hpp"

#include <string>
#include <vector>

namespace plocrl {

struct DescriptorOptions {
  int theta_bins = 8;     // azimuth bins over [-180, 180)
  int tilt_bins = 6;      // tilt bins over [0, 90]
  int relative_bins = 6;  // angle-to-dominant-plane bins over [0, 180]
};

// The length of the vector descriptor() gives for these options.
std::size_t descriptor_size(const DescriptorOptions& options = DescriptorOptions());

// One name per component, in order ("normal_t3_p0", "relative_2",
// "obb_d1", "point_count", "n_regions", ...).
std::vector<std::string> descriptor_names(const DescriptorOptions& options = DescriptorOptions());

// The descriptor of a frame: its cloud, one normal per grid point (NaN =
// none, as estimate_normals gives) and its regions (as grow_regions gives).
// Throws std::invalid_argument for a normals/cloud size mismatch, bins < 1,
// or fewer than 3 valid points (no extents).
std::vector<double> descriptor(const OrganizedCloud& cloud, const std::vector<Point>& normals,
                               const std::vector<Region>& regions,
                               const DescriptorOptions& options = DescriptorOptions());

// The spherical angles of section 1, degrees: azimuth in [-180, 180]
// (0 when n_x = n_y = 0), tilt in [0, 180].
struct NormalAngles {
  double azimuth = 0, tilt = 0;
};
NormalAngles normal_angles(const Point& unit_normal);

}  // namespace plocrl
