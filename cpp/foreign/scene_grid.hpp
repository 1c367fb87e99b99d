#pragma once
// The organized grid of a cached scene. SceneData keeps each region's
// points but not where they lie on the grid (nor the points no region
// took), which the grid-based features need (adjacency, curved surfaces).
// So the scene's file is loaded again with its options and each region's
// points are found in the grid by their exact coordinates: the cached
// points are the loaded frame's floats, bit for bit (disk_cache.cpp stores
// them as float), so this never depends on segmenting again the same way
// (a disk cache made by another build).

#include "region.hpp"
#include "scene_data.hpp"
#include "scene_spec.hpp"

#include <string>
#include <vector>

namespace plocrl::foreign {

struct SceneGrid {
  CoreOptions options;  // the scene's, as it was segmented under
  OrganizedCloud cloud;
  std::vector<Region> regions;  // the cached regions, with their grid indices, masses and normals
};

// Throws UnknownScene, InputError, std::invalid_argument (as SceneCache::get).
SceneGrid scene_grid(const std::string& id, const SceneData& data);

}  // namespace plocrl::foreign
