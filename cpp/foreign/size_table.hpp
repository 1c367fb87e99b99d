#pragma once
// The region sizes of a loaded scene (pl_size.cpp keeps them with the
// scene), for the other foreign predicates that need them: the objects'
// areas (pl_objects.cpp) are the sizes the crops' rs_area sums, computed
// once for both.

#include "scene_data.hpp"
#include "size_features.hpp"

#include <cstddef>
#include <memory>

namespace plocrl::foreign {

// region_size of region i (0-based) of the scene, computed on the first
// call and kept while the scene stays loaded; throws as region_size (and
// again on the next call).
const RegionSize& scene_region_size(const std::shared_ptr<SceneData>& scene, std::size_t i);

}  // namespace plocrl::foreign
