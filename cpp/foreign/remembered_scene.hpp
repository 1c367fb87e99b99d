#pragma once
// The last scene a thread asked about, with what was derived from it (the
// feature predicates of pl_features, pl_size, pl_support and pl_curved
// share it): a proof asks about one example's scene many times in a row.
// The scene is held weakly: only the SceneCache's slot and calls in
// progress own a scene, so one the cache drops (flush, eviction,
// re-registration) expires here too and the next query asks the cache
// again. The id atom is registered while remembered, so that its handle
// cannot be reused for another id; the last one of an ending thread stays
// registered (one atom).

#include "scene_data.hpp"

#include <SWI-cpp2.h>

#include <memory>
#include <utility>

namespace plocrl::foreign {

struct NothingDerived {};

template <class Derived = NothingDerived>
class RememberedScene {
 public:
  // The remembered scene when it is id's and still alive (then derived()
  // is what was remembered with it), else null.
  std::shared_ptr<SceneData> recall(atom_t id) const {
    return id == id_ ? scene_.lock() : std::shared_ptr<SceneData>();
  }
  const Derived& derived() const { return derived_; }

  void remember(atom_t id, const std::shared_ptr<SceneData>& scene, Derived derived = Derived()) {
    if (id != id_) {
      PL_register_atom(id);
      if (id_) PL_unregister_atom(id_);
      id_ = id;
    }
    scene_ = scene;
    derived_ = std::move(derived);
  }

  // Forget the scene and what was derived (the id stays registered until
  // replaced).
  void forget() {
    scene_.reset();
    derived_ = Derived();
  }

 private:
  atom_t id_ = 0;
  std::weak_ptr<SceneData> scene_;
  Derived derived_{};
};

}  // namespace plocrl::foreign
