#pragma once
// The registry of scenes (id -> file and options) and the cache of their
// segmentations: in memory, bounded to `capacity` scenes with
// least-recently-used eviction, backed by the disk cache (disk_cache.hpp).
//
// Threads: one mutex guards the registry and the LRU list and is never held
// while a scene is read or segmented; each cached scene has its own load
// mutex, so that concurrent queries on one scene segment it once while
// queries on other scenes go on. A SceneData stays alive for as long as a
// caller holds it, even after eviction.

#include "disk_cache.hpp"
#include "scene_data.hpp"
#include "scene_spec.hpp"

#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace plocrl::foreign {

struct CacheStatistics {
  std::size_t capacity = 0, scenes_in_memory = 0, registered = 0;
  long memory_hits = 0, memory_misses = 0;  // get() found the scene loaded / had to load it
  long disk_hits = 0, disk_misses = 0, disk_corrupt = 0, disk_writes = 0, disk_write_failures = 0;
  long segmentations = 0, evictions = 0;
  // disk hits that held the scene's curved summary; files written again
  // with one (store_curved)
  long curved_disk_hits = 0, curved_writes = 0;
  long regions_computed = 0, pairs_computed = 0, directional_computed = 0, sets_computed = 0;
  double segment_ms = 0;  // total wall time spent segmenting
};

class SceneCache {
 public:
  static SceneCache& instance();

  // Adds or replaces a scene; replacing it with another file or options
  // drops its cached segmentation from memory.
  void register_scene(const SceneSpec& spec);
  // True if the id was registered.
  bool forget(const std::string& id);
  bool registered(const std::string& id) const;
  // Throws UnknownScene.
  SceneSpec spec(const std::string& id) const;
  std::vector<std::string> ids() const;  // in registration order

  // The loaded scene, segmenting it (or reading it from disk) on first use.
  // Throws UnknownScene, InputError, std::invalid_argument.
  std::shared_ptr<SceneData> get(const std::string& id);

  // Writes the scene's disk cache file again with its curved summary, if
  // data is still the scene's loaded segmentation (not one of a scene
  // since re-registered or evicted) and the disk cache is on; a failed
  // write only costs time. summary has one entry per region of data.
  void store_curved(const std::string& id, const SceneData& data, const CurvedSummary& summary);
  // Whether store_curved would write: the scene is still data, it was read
  // from or written to a disk cache folder, and that is still the disk
  // cache's folder.
  bool disk_backed(const std::string& id, const SceneData& data);

  void set_capacity(std::size_t scenes);  // >= 1; evicts at once
  void flush();                           // memory only
  void set_disk_dir(const std::string& dir);  // "" turns the disk cache off
  std::string disk_dir() const;
  std::size_t clear_disk();

  CacheStatistics statistics() const;
  void reset_statistics();

 private:
  SceneCache();
  struct Slot {
    SceneSpec spec;
    std::list<std::string>::iterator lru_position;  // in lru_, while in memory_
    std::mutex load_mutex;
    std::shared_ptr<SceneData> data;
    // where data was read from or written to on disk ("" dir: nowhere);
    // set with data
    std::string disk_dir;
    DiskKey disk_key;
  };
  // The folder and key of the disk cache file of scene id while it still
  // holds data and the disk cache is still that folder; nullopt otherwise.
  std::optional<std::pair<std::string, DiskKey>> disk_home(const std::string& id, const SceneData& data);
  void drop_locked(const std::string& id);
  std::shared_ptr<SceneData> load(Slot& slot);
  void evict_locked(const std::string& keep);

  mutable std::mutex mutex_;
  std::map<std::string, SceneSpec> registry_;
  std::vector<std::string> order_;
  std::unordered_map<std::string, std::shared_ptr<Slot>> memory_;
  std::list<std::string> lru_;  // most recently used first
  std::size_t capacity_;
  std::string disk_dir_;

  // write_file_atomically's temporary name is per process, not per thread:
  // two threads writing the same cache file (two ids of one frame) take turns.
  std::mutex disk_write_mutex_;

  FeatureCounters counters_;
  std::atomic<long> memory_hits_{0}, memory_misses_{0}, disk_hits_{0}, disk_misses_{0}, disk_corrupt_{0},
      disk_writes_{0}, disk_write_failures_{0}, segmentations_{0}, evictions_{0}, curved_disk_hits_{0},
      curved_writes_{0};
  std::atomic<long long> segment_us_{0};
};

}  // namespace plocrl::foreign
