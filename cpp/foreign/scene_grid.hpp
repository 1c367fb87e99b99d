#pragma once
// The organized grid of a cached scene. SceneData keeps each region's
// points but not where they lie on the grid (nor the points no region
// took), which the grid-based features need (adjacency, curved surfaces).
// So the scene's file is loaded again with its options and each region's
// points are found in the grid by their exact coordinates: the cached
// points are the loaded frame's floats, bit for bit (disk_cache.cpp stores
// them as float), so this never depends on segmenting again the same way
// (a disk cache made by another build).
//
// A scene that lives only in memory kept its segmentation's cloud, normals,
// region indices and distance threshold (segmented_frame.hpp): while the scene's file and
// options are still those it was segmented under, the grid is made of
// them instead, the same bit for bit, and nothing is loaded or estimated.

#include "region.hpp"
#include "scene_data.hpp"
#include "scene_spec.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace plocrl::foreign {

struct SceneGrid {
  CoreOptions options;  // the scene's, as it was segmented under
  std::shared_ptr<const OrganizedCloud> cloud;
  std::vector<Region> regions;  // the cached regions, with their grid indices, masses and normals
  // estimate_normals(*cloud, options.normals) when the segmentation's were
  // kept, else null (grid_normals)
  std::shared_ptr<const std::vector<Point>> normals;
  // effective_distance_threshold(*cloud, options.params) when the
  // segmentation's was kept (grid_delta)
  std::optional<double> delta;
};

// The grid of the scene's kept frame when it has one made under its
// current file and options, else load_scene_grid. Throws UnknownScene,
// InputError, std::invalid_argument (as SceneCache::get).
SceneGrid scene_grid(const std::string& id, const SceneData& data);

// The grid from the scene's file loaded again, without normals; the same
// errors.
SceneGrid load_scene_grid(const std::string& id, const SceneData& data);

// The grid's normals: the kept ones, or estimated now (and kept in grid).
const std::vector<Point>& grid_normals(SceneGrid& grid);

// The segmentation's distance threshold: the kept one, or computed now.
double grid_delta(const SceneGrid& grid);

}  // namespace plocrl::foreign
