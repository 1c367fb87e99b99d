#include "scene_grid.hpp"

#include "frame.hpp"

#include "scene_cache.hpp"

#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace plocrl::foreign {

namespace {

// A point's exact coordinates as a key.
struct PointKey {
  std::uint32_t x, y, z;
  bool operator==(const PointKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const {
    return std::size_t(k.x) * 0x9E3779B97F4A7C15ull ^ std::size_t(k.y) * 0xC2B2AE3D27D4EB4Full ^ std::size_t(k.z);
  }
};
PointKey key_of(const Point& p) {
  PointKey k;
  std::memcpy(&k.x, &p.x(), 4);
  std::memcpy(&k.y, &p.y(), 4);
  std::memcpy(&k.z, &p.z(), 4);
  return k;
}

}  // namespace

SceneGrid scene_grid(const std::string& id, const SceneData& data) {
  const SceneSpec spec = SceneCache::instance().spec(id);
  SceneGrid out;
  out.options = core_options(spec.options);
  out.cloud = load_frame(spec.file, out.options.frame);
  std::unordered_map<PointKey, int, PointKeyHash> grid_index;
  grid_index.reserve(out.cloud.size());
  for (std::size_t i = 0; i < out.cloud.size(); ++i)
    if (out.cloud.valid(i)) grid_index.emplace(key_of(out.cloud.points[i]), int(i));
  out.regions.resize(data.region_count());
  for (std::size_t r = 0; r < out.regions.size(); ++r) {
    const RegionData& d = data.region_data(r);
    Region& region = out.regions[r];
    region.normal = d.normal;
    region.mass = d.mass;
    region.indices.reserve(d.points.size());
    for (const Point& p : d.points) {
      const auto it = grid_index.find(key_of(p));
      if (it != grid_index.end()) region.indices.push_back(it->second);
    }
  }
  return out;
}

}  // namespace plocrl::foreign
