// A value computed once per loaded scene (its support classification, its
// contact table), kept while the scene lives.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace plocrl::foreign {

class SceneData;

// Keyed by the scene's identity (its SceneData's control block), not its
// id: a scene the cache drops and loads again, or re-registers with other
// options, is another key, so a stale value is never served. Entries whose
// scene has gone are pruned as the table grows.
template <class T>
class PerSceneTable {
 public:
  // The scene's value, compute(*scene) on first use.
  template <class Compute>
  std::shared_ptr<const T> get(const std::shared_ptr<SceneData>& scene, Compute&& compute) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = table_.find(scene);
      if (it != table_.end()) return it->second;
    }
    // Computed outside the lock (a full frame takes milliseconds); two
    // threads may both compute a scene, with the same result.
    auto value = std::make_shared<const T>(compute(*scene));
    computed_.fetch_add(1, std::memory_order_relaxed);
    std::lock_guard<std::mutex> lock(mutex_);
    if (table_.size() >= prune_at_) {
      for (auto it = table_.begin(); it != table_.end();) it = it->first.expired() ? table_.erase(it) : std::next(it);
      prune_at_ = std::max<std::size_t>(64, 2 * table_.size());
    }
    return table_.emplace(scene, std::move(value)).first->second;
  }
  void flush() {
    std::lock_guard<std::mutex> lock(mutex_);
    table_.clear();
    prune_at_ = 64;
  }
  long computed() const { return computed_.load(); }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex_);
    return table_.size();
  }

 private:
  std::mutex mutex_;
  std::map<std::weak_ptr<SceneData>, std::shared_ptr<const T>, std::owner_less<std::weak_ptr<SceneData>>> table_;
  std::size_t prune_at_ = 64;
  std::atomic<long> computed_{0};
};

}  // namespace plocrl::foreign
