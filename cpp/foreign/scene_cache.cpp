#include "scene_cache.hpp"

#include "curved_summary.hpp"
#include "disk_cache.hpp"
#include "scene_errors.hpp"
#include "segmented_frame.hpp"
#include "pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>

namespace plocrl::foreign {

namespace {

// $PLOCRL_CACHE_SIZE, else 256 scenes: a uw-objects crop needs well under
// 1 MB, a full Kinect frame a few MB (about 8 MB more with the disk cache
// off, its cloud and normals kept: segmented_frame.hpp).
std::size_t default_capacity() {
  if (const char* s = std::getenv("PLOCRL_CACHE_SIZE")) {
    const long n = std::atol(s);
    if (n >= 1) return std::size_t(n);
  }
  return 256;
}

std::vector<RegionData> region_data(const Segmentation& segmentation) {
  std::vector<RegionData> out;
  out.reserve(segmentation.regions.size());
  for (const Region& region : segmentation.regions)
    out.push_back({region_points(segmentation.cloud, region), region.mass, region.normal});
  return out;
}

// What the grid-based features take from a segmentation that no disk cache
// file holds (segmented_frame.hpp); null for a PCD cloud.
std::shared_ptr<const SegmentedFrame> kept_frame(const SceneSpec& spec, const CoreOptions& options,
                                                 Segmentation& segmentation) {
  if (options.kind == InputKind::point_cloud) return nullptr;
  auto frame = std::make_shared<SegmentedFrame>();
  frame->source = frame_source(spec.file, options);
  frame->cloud = std::move(segmentation.cloud);
  frame->normals = std::move(segmentation.normals);
  frame->delta = segmentation.delta;
  frame->region_indices.reserve(segmentation.regions.size());
  for (Region& region : segmentation.regions) frame->region_indices.push_back(std::move(region.indices));
  return frame;
}

}  // namespace

SceneCache& SceneCache::instance() {
  static SceneCache cache;
  return cache;
}

SceneCache::SceneCache() : capacity_(default_capacity()), disk_dir_(default_cache_dir()) {}

void SceneCache::register_scene(const SceneSpec& spec) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = registry_.find(spec.id);
  if (it == registry_.end()) {
    registry_.emplace(spec.id, spec);
    order_.push_back(spec.id);
    return;
  }
  if (it->second.same_source(spec)) return;
  it->second = spec;
  drop_locked(spec.id);
}

void SceneCache::drop_locked(const std::string& id) {
  auto it = memory_.find(id);
  if (it == memory_.end()) return;
  lru_.erase(it->second->lru_position);
  memory_.erase(it);
}

bool SceneCache::forget(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  drop_locked(id);
  order_.erase(std::remove(order_.begin(), order_.end(), id), order_.end());
  return registry_.erase(id) > 0;
}

bool SceneCache::registered(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return registry_.count(id) > 0;
}

SceneSpec SceneCache::spec(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = registry_.find(id);
  if (it == registry_.end()) throw UnknownScene(id);
  return it->second;
}

std::vector<std::string> SceneCache::ids() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return order_;
}

void SceneCache::evict_locked(const std::string& keep) {
  while (memory_.size() > capacity_) {
    // The least recently used scene that is not the one being fetched.
    auto victim = std::find_if(lru_.rbegin(), lru_.rend(), [&](const std::string& id) { return id != keep; });
    if (victim == lru_.rend()) break;
    const std::string victim_id = *victim;  // drop_locked erases the list node
    drop_locked(victim_id);
    ++evictions_;
  }
}

std::shared_ptr<SceneData> SceneCache::get(const std::string& id) {
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto reg = registry_.find(id);
    if (reg == registry_.end()) throw UnknownScene(id);
    auto it = memory_.find(id);
    if (it != memory_.end()) {
      slot = it->second;
      lru_.splice(lru_.begin(), lru_, slot->lru_position);  // O(1), iterators stay valid
    } else {
      slot = std::make_shared<Slot>();
      slot->spec = reg->second;
      slot->lru_position = lru_.insert(lru_.begin(), id);
      memory_.emplace(id, slot);
      evict_locked(id);
    }
  }
  // Only this scene's lock while reading or segmenting it.
  std::lock_guard<std::mutex> load_lock(slot->load_mutex);
  if (slot->data) {
    ++memory_hits_;
    return slot->data;
  }
  ++memory_misses_;
  try {
    slot->data = load(*slot);
  } catch (...) {
    // A scene that cannot be loaded takes no room in the cache; the next
    // query tries again and raises the same error.
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = memory_.find(id);
    if (it != memory_.end() && it->second == slot) drop_locked(id);
    throw;
  }
  return slot->data;
}

std::shared_ptr<SceneData> SceneCache::load(Slot& slot) {
  const SceneSpec& spec = slot.spec;
  const CoreOptions options = core_options(spec);
  const std::string dir = disk_dir();
  DiskKey key;
  std::vector<RegionData> regions;
  slot.disk_dir.clear();
  if (!dir.empty()) {
    key = disk_key(spec, options);
    std::optional<CurvedSummary> curved;
    switch (read_disk_cache(dir, key, regions, curved)) {
      case DiskRead::hit: {
        ++disk_hits_;
        slot.disk_dir = dir;
        slot.disk_key = key;
        std::shared_ptr<const CurvedSummary> stored;
        if (curved) {
          ++curved_disk_hits_;
          stored = std::make_shared<const CurvedSummary>(std::move(*curved));
        }
        return std::make_shared<SceneData>(std::move(regions), counters_, std::move(stored));
      }
      case DiskRead::missing:
        ++disk_misses_;
        break;
      case DiskRead::corrupt:
        ++disk_corrupt_;
        break;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  Segmentation segmentation = segment_file(spec.file, options.frame, options.normals, options.params);
  regions = region_data(segmentation);
  segment_us_ += std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count();
  ++segmentations_;
  if (dir.empty())
    return std::make_shared<SceneData>(std::move(regions), counters_, nullptr,
                                       kept_frame(spec, options, segmentation));
  {
    std::lock_guard<std::mutex> lock(disk_write_mutex_);
    if (write_disk_cache(dir, key, regions)) {
      ++disk_writes_;
      slot.disk_dir = dir;
      slot.disk_key = key;
    } else {
      ++disk_write_failures_;
    }
  }
  return std::make_shared<SceneData>(std::move(regions), counters_);
}

std::optional<std::pair<std::string, DiskKey>> SceneCache::disk_home(const std::string& id, const SceneData& data) {
  const std::string current = disk_dir();
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = memory_.find(id);
    if (it == memory_.end()) return std::nullopt;
    slot = it->second;
  }
  std::lock_guard<std::mutex> load_lock(slot->load_mutex);
  if (slot->data.get() != &data || slot->disk_dir.empty() || slot->disk_dir != current) return std::nullopt;
  return std::make_pair(slot->disk_dir, slot->disk_key);
}

void SceneCache::store_curved(const std::string& id, const SceneData& data, const CurvedSummary& summary) {
  const auto home = disk_home(id, data);
  if (!home) return;
  std::lock_guard<std::mutex> lock(disk_write_mutex_);
  if (write_disk_cache(home->first, home->second, data.regions(), &summary))
    ++curved_writes_;
  else
    ++disk_write_failures_;
}

bool SceneCache::disk_backed(const std::string& id, const SceneData& data) { return disk_home(id, data).has_value(); }

void SceneCache::set_capacity(std::size_t scenes) {
  if (scenes < 1) throw std::invalid_argument("the cache must hold at least one scene");
  std::lock_guard<std::mutex> lock(mutex_);
  capacity_ = scenes;
  evict_locked("");
}

void SceneCache::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  memory_.clear();
  lru_.clear();
}

void SceneCache::set_disk_dir(const std::string& dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  disk_dir_ = dir;
}

std::string SceneCache::disk_dir() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return disk_dir_;
}

std::size_t SceneCache::clear_disk() {
  const std::string dir = disk_dir();
  return dir.empty() ? 0 : clear_disk_cache(dir);
}

CacheStatistics SceneCache::statistics() const {
  CacheStatistics s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s.capacity = capacity_;
    s.scenes_in_memory = memory_.size();
    s.registered = registry_.size();
  }
  s.memory_hits = memory_hits_;
  s.memory_misses = memory_misses_;
  s.disk_hits = disk_hits_;
  s.disk_misses = disk_misses_;
  s.disk_corrupt = disk_corrupt_;
  s.disk_writes = disk_writes_;
  s.disk_write_failures = disk_write_failures_;
  s.segmentations = segmentations_;
  s.evictions = evictions_;
  s.curved_disk_hits = curved_disk_hits_;
  s.curved_writes = curved_writes_;
  s.regions_computed = counters_.regions;
  s.pairs_computed = counters_.pairs;
  s.directional_computed = counters_.directional;
  s.sets_computed = counters_.sets;
  s.segment_ms = double(segment_us_.load()) / 1000.0;
  return s;
}

void SceneCache::reset_statistics() {
  for (auto* c : {&memory_hits_, &memory_misses_, &disk_hits_, &disk_misses_, &disk_corrupt_, &disk_writes_,
                  &disk_write_failures_, &segmentations_, &evictions_, &curved_disk_hits_, &curved_writes_})
    *c = 0;
  counters_.regions = 0;
  counters_.pairs = 0;
  counters_.directional = 0;
  counters_.sets = 0;
  segment_us_ = 0;
}

}  // namespace plocrl::foreign
