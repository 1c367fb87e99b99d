// Support and background predicates of plocrl4pl (lever 1 of the ablation): each
// region's role (object, support, background) and its relation to the
// support plane, from classify_support (cpp/core/support.hpp), computed on
// the first query about a scene and kept while the scene stays loaded.
// The documented predicates are in library(plocrl/support). Registered in
// module plocrl_support_native (support_native.pl).

#define PROLOG_MODULE "plocrl_support_native"

#include "errors_pl.hpp"
#include "per_scene_table.hpp"
#include "region_term.hpp"
#include "remembered_scene.hpp"
#include "scene_cache.hpp"
#include "support_table.hpp"
#include "terms_pl.hpp"

#include "support.hpp"

#include <SWI-cpp2.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

using namespace plocrl;
using namespace plocrl::foreign;

namespace {

SupportScene classify(const SceneData& scene) {
  std::vector<RegionView> views;
  views.reserve(scene.region_count());
  for (std::size_t i = 0; i < scene.region_count(); ++i) {
    const RegionData& r = scene.region_data(i);
    views.push_back({r.points.data(), r.points.size(), r.normal});
  }
  return classify_support(views);
}

// The classification of each loaded scene.
PerSceneTable<SupportScene>& support_table() {
  static PerSceneTable<SupportScene> table;
  return table;
}

struct SceneSupport {
  std::shared_ptr<SceneData> scene;
  std::shared_ptr<const SupportScene> support;
};

// The scene of an id atom and its classification. Each thread remembers
// the last scene it asked about with its classification
// (remembered_scene.hpp): a proof's run of queries on one example skips
// both lookups.
thread_local RememberedScene<std::shared_ptr<const SupportScene>> last_support;

SceneSupport scene_support(atom_t id) {
  if (std::shared_ptr<SceneData> scene = last_support.recall(id)) return {scene, last_support.derived()};
  std::shared_ptr<SceneData> scene = SceneCache::instance().get(atom_string(id));
  std::shared_ptr<const SupportScene> support = support_table().get(scene, classify);
  last_support.remember(id, scene, support);
  return {std::move(scene), std::move(support)};
}

SceneSupport scene_support(const PlTerm& id) {
  atom_t a;
  if (!PL_get_atom(id.C_, &a) || !PL_is_atom(id.C_)) throw PlTypeError("atom", id);
  return scene_support(a);
}

// The role atoms, made once (PL_new_atom keeps a reference).
atom_t role_atom(RegionRole role) {
  static const atom_t atoms[3] = {PL_new_atom(role_name(RegionRole::object)),
                                  PL_new_atom(role_name(RegionRole::support)),
                                  PL_new_atom(role_name(RegionRole::background))};
  return atoms[int(role)];
}

double angle_to_up_deg(const SupportScene& s, const RegionData& r) {
  // The region's normal turned toward the camera (the side it shows): 0
  // for a face looking up like the support, 90 for an upright face, 180
  // for a face looking down.
  Point n = r.normal;
  if (n.dot(r.mass) > 0) n = -n;
  const double c = std::clamp(double(n.normalized().dot(s.up)), -1.0, 1.0);
  return std::acos(c) * 180.0 / 3.14159265358979323846;
}

bool unify_float(const PlTerm& t, double v) { return PL_unify_float(t.C_, v); }

}  // namespace

std::shared_ptr<const SupportScene> plocrl::foreign::scene_support_of(const std::shared_ptr<SceneData>& scene) {
  return support_table().get(scene, classify);
}

// support_role_native(+Region, ?Role): object, support or background;
// errors as region_ref/3 and the feature predicates.
PREDICATE(support_role_native, 2) {
  return translate_errors([&] {
    atom_t id;
    long n;
    region_parts(PL_A1.C_, id, n);
    const SceneSupport s = scene_support(id);
    return bool(PL_unify_atom(PL_A2.C_, role_atom(s.support->roles[region_index(id, *s.scene, n)])));
  });
}

// support_roles_native(+Id, -Roles): the roles of regions 1..n, in order.
PREDICATE(support_roles_native, 2) {
  return translate_errors([&] {
    const SceneSupport s = scene_support(PL_A1);
    PlTerm_tail list(PL_A2);
    for (RegionRole role : s.support->roles) {
      PlTerm_var e;
      PlCheck(PL_put_atom(e.C_, role_atom(role)));
      if (!list.append(e)) return false;
    }
    return list.close();
  });
}

// support_value_native(+Region, +Name, -Value): mass_height, base_height
// (metres above the support plane) or angle (degrees between the region's
// visible normal and the support's up); fails for a scene without support.
PREDICATE(support_value_native, 3) {
  return translate_errors([&] {
    static const atom_t mass_height = PL_new_atom("mass_height"), base_height = PL_new_atom("base_height"),
                        angle = PL_new_atom("angle");
    atom_t id, name;
    long n;
    region_parts(PL_A1.C_, id, n);
    if (!PL_get_atom(PL_A2.C_, &name)) throw PlTypeError("atom", PL_A2);
    if (name != mass_height && name != base_height && name != angle) throw PlDomainError("support_value", PL_A2);
    const SceneSupport s = scene_support(id);
    const std::size_t i = region_index(id, *s.scene, n);
    if (!s.support->has_support) return false;
    if (name == mass_height) return unify_float(PL_A3, s.support->mass_height[i]);
    if (name == base_height) return unify_float(PL_A3, s.support->base_height[i]);
    return unify_float(PL_A3, angle_to_up_deg(*s.support, s.scene->region_data(i)));
  });
}

// support_scene_native(+Id, -Info): support_scene(Seed, up(X, Y, Z),
// Offset, Core, depth(Near, Far)), Seed and Core region numbers (0 =
// none), Near and Far the object's depth interval in metres (0 when there
// is none).
PREDICATE(support_scene_native, 2) {
  return translate_errors([&] {
    const SceneSupport s = scene_support(PL_A1);
    const SupportScene& r = *s.support;
    const auto finite = [](double v) { return std::isfinite(v) ? v : 0.0; };
    PlTerm_var info;
    PlCheck(info.unify_term(PlCompound(
        "support_scene",
        PlTermv(PlTerm_integer(r.support_seed + 1),
                PlCompound("up", PlTermv(PlTerm_float(r.up.x()), PlTerm_float(r.up.y()), PlTerm_float(r.up.z()))),
                PlTerm_float(r.offset), PlTerm_integer(r.core + 1),
                PlCompound("depth", PlTermv(PlTerm_float(finite(r.object_near)), PlTerm_float(finite(r.object_far))))))));
    return PL_A2.unify_term(info);
  });
}

// support_cache_flush_native, support_cache_statistics_native(-Computed, -Held)
PREDICATE(support_cache_flush_native, 0) {
  support_table().flush();
  last_support.forget();
  return true;
}

PREDICATE(support_cache_statistics_native, 2) {
  return PL_A1.unify_integer(support_table().computed()) && PL_A2.unify_integer(long(support_table().size()));
}
