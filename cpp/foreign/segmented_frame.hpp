#pragma once
// What segmenting a scene's frame made besides its regions' points: the
// organized cloud, every point's normal, each region's grid indices and
// the distance threshold.
// A scene that lives only in memory (the disk cache off, as a
// classifier's frames) keeps them with its SceneData, so that the
// grid-based features (curved surfaces, adjacency) take them instead of
// loading the frame again and estimating its normals once more
// (scene_grid.hpp): on a 640x480 table_1 frame that saves about 13 ms
// CPU (the load, the normals, and finding each region point in the grid by
// its coordinates, about 4 ms each, and the threshold's pass). They go with the SceneData (a full
// frame's take about 8 MB). A scene read from or written to the disk cache keeps none: its
// cache holds hundreds of scenes, and its curved summary is read back.
//
// Only a depth image's frame is kept: its points are back-projected from
// distinct pixels, so no two valid points share their coordinates and each
// region point's grid index is the one scene_grid finds by coordinates (a
// PCD file may repeat a point; its scenes load their grid again).

#include "cloud.hpp"
#include "scene_spec.hpp"

#include <string>
#include <vector>

namespace plocrl::foreign {

struct SegmentedFrame {
  // frame_source() of the file and options it was segmented under; used
  // only while the scene's are still the same
  std::string source;
  OrganizedCloud cloud;
  std::vector<Point> normals;                    // estimate_normals(cloud, options.normals)
  double delta = 0;                              // effective_distance_threshold(cloud, options.params)
  std::vector<std::vector<int>> region_indices;  // per region, in growth order
};

inline std::string frame_source(const std::string& file, const CoreOptions& options) {
  return file + '\n' + parameter_text(options);
}

}  // namespace plocrl::foreign
