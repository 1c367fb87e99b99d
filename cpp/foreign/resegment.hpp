#pragma once
// A cached scene's frame segmented again, for what the cache does not keep
// (the organized cloud, every pixel's label): the pictures and the label
// grid of library(plocrl/render) and the workbench.

#include "scene_spec.hpp"

#include "pipeline.hpp"

#include <string>
#include <vector>

namespace plocrl::foreign {

struct Resegmented {
  SceneSpec spec;
  CoreOptions options;
  Segmentation seg;
};

// Scene id's frame segmented again with the cache's options, once every
// region number in regions is known to the cached segmentation (else
// UnknownRegion); another region count than the cache's is an error
// naming predicate.
Resegmented segment_again(const std::string& id, const std::vector<int>& regions, const std::string& predicate);

}  // namespace plocrl::foreign
