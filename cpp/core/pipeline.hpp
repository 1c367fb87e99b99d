#pragma once
// One frame through the segmentation pipeline: load, normals, region
// growing (report 3), with the time of each step.

#include "cloud.hpp"
#include "frame.hpp"
#include "normals.hpp"
#include "region.hpp"
#include "segment.hpp"

#include <string>
#include <vector>

namespace plocrl {

struct Segmentation {
  OrganizedCloud cloud;
  std::vector<Point> normals;  // one per grid point, NaN = none
  std::vector<Region> regions;
  double delta = 0;  // the distance threshold the growth used (effective_distance_threshold)
  double load_ms = 0, normals_ms = 0, grow_ms = 0;  // steady_clock wall time
};

// Loads path with load_frame, then segments it. params' camera_density,
// xstep and ystep are taken from the frame options (3.2.2).
Segmentation segment_file(const std::string& path, const FrameOptions& frame, const NormalOptions& normals,
                          SegmentParams params);

// Segments a cloud already in memory; params are used as given.
Segmentation segment_cloud(OrganizedCloud cloud, const NormalOptions& normals, const SegmentParams& params);

}  // namespace plocrl
