#include "resegment.hpp"

#include "scene_cache.hpp"
#include "scene_errors.hpp"

#include <stdexcept>
#include <utility>

namespace plocrl::foreign {

Resegmented segment_again(const std::string& id, const std::vector<int>& regions, const std::string& predicate) {
  SceneCache& cache = SceneCache::instance();
  SceneSpec spec = cache.spec(id);
  const std::size_t cached = cache.get(id)->region_count();
  for (int n : regions)
    if (n < 1 || std::size_t(n) > cached) throw UnknownRegion(id, n, cached);
  CoreOptions options = core_options(spec);
  Segmentation seg = segment_file(spec.file, options.frame, options.normals, options.params);
  if (seg.regions.size() != cached)
    throw std::runtime_error(predicate + ": segmenting " + spec.file + " again gave " +
                             std::to_string(seg.regions.size()) + " regions, the cache holds " +
                             std::to_string(cached));
  return {std::move(spec), std::move(options), std::move(seg)};
}

}  // namespace plocrl::foreign
