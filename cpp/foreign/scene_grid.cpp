#include "scene_grid.hpp"

#include "frame.hpp"
#include "normals.hpp"
#include "segment.hpp"

#include "scene_cache.hpp"
#include "segmented_frame.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

namespace plocrl::foreign {

namespace {

// The grid index of each valid point by its exact coordinates: an open
// addressing table of indices into the cloud (keys compared bit for bit in
// the cloud itself). A node-based std::unordered_map took 50 ms on a
// 640x480 frame, more than segmenting it.
class PointIndex {
 public:
  explicit PointIndex(const OrganizedCloud& cloud) : cloud_(cloud) {
    std::size_t size = 16;
    while (size < 2 * cloud.size()) size *= 2;
    slots_.assign(size, -1);
    mask_ = size - 1;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!cloud.valid(i)) continue;
      std::size_t s = hash(cloud.points[i]) & mask_;
      while (slots_[s] >= 0 && !same(cloud.points[std::size_t(slots_[s])], cloud.points[i])) s = (s + 1) & mask_;
      if (slots_[s] < 0) slots_[s] = int(i);  // the first of two equal points keeps the slot
    }
  }
  // The grid index of p, or -1.
  int find(const Point& p) const {
    for (std::size_t s = hash(p) & mask_;; s = (s + 1) & mask_) {
      const int i = slots_[s];
      if (i < 0 || same(cloud_.points[std::size_t(i)], p)) return i;
    }
  }

 private:
  static std::uint32_t bits(float v) {
    std::uint32_t b;
    std::memcpy(&b, &v, 4);
    return b;
  }
  static bool same(const Point& a, const Point& b) {
    return bits(a.x()) == bits(b.x()) && bits(a.y()) == bits(b.y()) && bits(a.z()) == bits(b.z());
  }
  static std::size_t hash(const Point& p) {
    const std::uint64_t h = std::uint64_t(bits(p.x())) * 0x9E3779B97F4A7C15ull ^
                            std::uint64_t(bits(p.y())) * 0xC2B2AE3D27D4EB4Full ^ std::uint64_t(bits(p.z()));
    return std::size_t(h ^ (h >> 29));
  }
  const OrganizedCloud& cloud_;
  std::vector<int> slots_;
  std::size_t mask_ = 0;
};

// A region of the grid with the scene's mass and normal; its indices are
// the caller's to fill.
Region grid_region(const RegionData& d) {
  Region region;
  region.normal = d.normal;
  region.mass = d.mass;
  return region;
}

}  // namespace

SceneGrid scene_grid(const std::string& id, const SceneData& data) {
  const std::shared_ptr<const SegmentedFrame>& frame = data.frame();
  if (!frame || frame->region_indices.size() != data.region_count()) return load_scene_grid(id, data);
  const SceneSpec spec = SceneCache::instance().spec(id);
  SceneGrid out;
  out.options = core_options(spec);
  if (frame->source != frame_source(spec.file, out.options)) return load_scene_grid(id, data);
  // Views into the frame, which keeps them alive as long as the grid.
  out.cloud = std::shared_ptr<const OrganizedCloud>(frame, &frame->cloud);
  out.normals = std::shared_ptr<const std::vector<Point>>(frame, &frame->normals);
  out.delta = frame->delta;
  out.regions.reserve(data.region_count());
  for (std::size_t r = 0; r < data.region_count(); ++r) {
    out.regions.push_back(grid_region(data.region_data(r)));
    out.regions.back().indices = frame->region_indices[r];
  }
  return out;
}

SceneGrid load_scene_grid(const std::string& id, const SceneData& data) {
  const SceneSpec spec = SceneCache::instance().spec(id);
  SceneGrid out;
  out.options = core_options(spec);
  auto cloud = std::make_shared<OrganizedCloud>(load_frame(spec.file, out.options.frame));
  out.cloud = cloud;
  const PointIndex grid_index(*cloud);
  out.regions.reserve(data.region_count());
  for (std::size_t r = 0; r < data.region_count(); ++r) {
    const RegionData& d = data.region_data(r);
    Region& region = out.regions.emplace_back(grid_region(d));
    region.indices.reserve(d.points.size());
    for (const Point& p : d.points)
      if (const int i = grid_index.find(p); i >= 0) region.indices.push_back(i);
  }
  return out;
}

const std::vector<Point>& grid_normals(SceneGrid& grid) {
  if (!grid.normals)
    grid.normals = std::make_shared<const std::vector<Point>>(estimate_normals(*grid.cloud, grid.options.normals));
  return *grid.normals;
}

double grid_delta(const SceneGrid& grid) {
  return grid.delta ? *grid.delta : effective_distance_threshold(*grid.cloud, grid.options.params);
}

}  // namespace plocrl::foreign
