// Adjacency and edge convexity predicates of plocrl4pl: which regions of a
// scene touch (adjacency.hpp) and whether the edge between two touching
// planar regions is convex or concave (convexity.hpp), for
// library(plocrl/adjacency). Registered in module plocrl_adjacency_native
// (adjacency_native.pl).
//
// Cache: the contacts need the label grid, which SceneData does not keep;
// so the first query about a scene takes the segmentation's grid, which
// a scene that lives only in memory keeps, or loads its frame again
// (scene_grid.hpp), finds every pair of regions in contact and the edge kind of each, and
// keeps that table beside the scene, keyed by its SceneData (a weak
// reference): a flush, an eviction or a re-registration makes a new
// SceneData and the next query computes the table again.

#define PROLOG_MODULE "plocrl_adjacency_native"

// The core's headers first: SWI-cpp2.h defines macros (A1, ...) that
// OpenCV's and Eigen's templates would meet otherwise.
#include "adjacency.hpp"
#include "convexity.hpp"

#include "errors_pl.hpp"
#include "per_scene_table.hpp"
#include "region_term.hpp"
#include "remembered_scene.hpp"
#include "scene_cache.hpp"
#include "scene_grid.hpp"

#include <SWI-cpp2.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

using namespace plocrl;
using namespace plocrl::foreign;

namespace {

// Every pair of a scene's regions in contact, sorted by (a, b), with their
// points next to the edge, and the edge kind of each.
struct ContactTable {
  std::vector<RegionContact> contacts;
  std::vector<EdgeKind> kinds;

  const RegionContact* find(std::size_t i, std::size_t j, EdgeKind* kind = nullptr) const {
    const int a = int(std::min(i, j)), b = int(std::max(i, j));
    const auto it = std::lower_bound(contacts.begin(), contacts.end(), std::make_pair(a, b),
                                     [](const RegionContact& c, const std::pair<int, int>& k) {
                                       return c.a != k.first ? c.a < k.first : c.b < k.second;
                                     });
    if (it == contacts.end() || it->a != a || it->b != b) return nullptr;
    if (kind) *kind = kinds[std::size_t(it - contacts.begin())];
    return &*it;
  }
};

Eigen::Vector3d as_double(const Point& p) { return p.cast<double>(); }

ContactTable compute(const std::string& id, const SceneData& data) {
  const SceneGrid grid = scene_grid(id, data);
  std::vector<std::vector<int>> indices;
  indices.reserve(grid.regions.size());
  for (const Region& r : grid.regions) indices.push_back(r.indices);
  ContactTable t;
  t.contacts = region_contacts(*grid.cloud, label_grid(grid.cloud->size(), indices));
  t.kinds.reserve(t.contacts.size());
  for (const RegionContact& c : t.contacts) {
    const RegionData &a = data.region_data(std::size_t(c.a)), &b = data.region_data(std::size_t(c.b));
    EdgeKind kind = EdgeKind::neither;
    // Judged by the two regions' points next to the edge (adjacency.hpp).
    // Points that coincide or a zero normal decide nothing (no such region
    // comes out of segmentation; a hand-made cache file might hold one).
    try {
      kind = edge_shape(as_double(c.near_a), as_double(a.normal), as_double(c.near_b), as_double(b.normal)).kind;
    } catch (const std::invalid_argument&) {
    }
    t.kinds.push_back(kind);
  }
  return t;
}

// Each loaded scene's contact table.
PerSceneTable<ContactTable>& adjacency_cache() {
  static PerSceneTable<ContactTable> cache;
  return cache;
}

// Each thread remembers its last scene with its table (remembered_scene.hpp).
thread_local RememberedScene<std::shared_ptr<const ContactTable>> last_scene;

struct SceneTable {
  std::shared_ptr<SceneData> scene;
  std::shared_ptr<const ContactTable> table;
};

SceneTable scene_table(atom_t id) {
  if (std::shared_ptr<SceneData> scene = last_scene.recall(id)) return {scene, last_scene.derived()};
  const std::string name = atom_string(id);
  std::shared_ptr<SceneData> scene = SceneCache::instance().get(name);
  std::shared_ptr<const ContactTable> table = adjacency_cache().get(scene, [&name](const SceneData& d) { return compute(name, d); });
  last_scene.remember(id, scene, table);
  return {std::move(scene), std::move(table)};
}

// Two regions of one scene: false for regions of two scenes or a region
// with itself (as the pair features, without loading the second scene);
// errors as region_parts for either and region_index for the first
// scene's.
struct Pair {
  SceneTable s;
  std::size_t i = 0, j = 0;
};

bool pair_of(term_t r1, term_t r2, Pair& p) {
  atom_t id1, id2;
  long n1, n2;
  region_parts(r1, id1, n1);
  region_parts(r2, id2, n2);
  p.s = scene_table(id1);
  p.i = region_index(id1, *p.s.scene, n1);
  if (id2 != id1) return false;
  p.j = region_index(id2, *p.s.scene, n2);
  return p.i != p.j;
}

atom_t kind_atom(EdgeKind kind) {
  static const atom_t atoms[3] = {PL_new_atom(edge_kind_name(EdgeKind::convex)),
                                  PL_new_atom(edge_kind_name(EdgeKind::concave)),
                                  PL_new_atom(edge_kind_name(EdgeKind::neither))};
  return atoms[int(kind)];
}

}  // namespace

// adjacency_contacts_native(+R1, +R2, -Count): the contacts of the pair
// (boundary pixels touching the other region, both ways; 0 for none).
PREDICATE(adjacency_contacts_native, 3) {
  return translate_errors([&]() -> foreign_t {
    Pair p;
    if (!pair_of(PL_A1.C_, PL_A2.C_, p)) return false;
    const RegionContact* c = p.s.table->find(p.i, p.j);
    return PL_unify_int64(PL_A3.C_, c ? std::int64_t(c->contacts) : 0);
  });
}

// adjacency_edge_native(+R1, +R2, ?Kind): the pair is adjacent and its edge
// is Kind (convex, concave or neither).
PREDICATE(adjacency_edge_native, 3) {
  return translate_errors([&]() -> foreign_t {
    Pair p;
    if (!pair_of(PL_A1.C_, PL_A2.C_, p)) return false;
    EdgeKind kind;
    const RegionContact* c = p.s.table->find(p.i, p.j, &kind);
    return c && adjacent(*c) && PL_unify_atom(PL_A3.C_, kind_atom(kind));
  });
}

// adjacency_neighbours_native(+Region, -Regions): the regions adjacent to
// Region, by number.
PREDICATE(adjacency_neighbours_native, 2) {
  return translate_errors([&]() -> foreign_t {
    atom_t id;
    long n;
    region_parts(PL_A1.C_, id, n);
    const SceneTable s = scene_table(id);
    const int i = int(region_index(id, *s.scene, n));
    PlTerm_tail list(PL_A2);
    for (const RegionContact& c : s.table->contacts) {
      if (!adjacent(c) || (c.a != i && c.b != i)) continue;
      const int other = c.a == i ? c.b : c.a;
      PlTerm_var r;
      PlCheck(r.unify_term(PlCompound("r", PlTermv(PlTerm_atom(id), PlTerm_integer(other + 1)))));
      if (!list.append(r)) return false;
    }
    return list.close();
  });
}

// adjacency_shape_native(+R1, +R2, -shape(Elevation12, Elevation21, Angle)):
// the raw values of the edge test (degrees, from R1's and R2's points next
// to their edge) for two regions in contact; fails for regions that do
// not touch.
PREDICATE(adjacency_shape_native, 3) {
  return translate_errors([&]() -> foreign_t {
    Pair p;
    if (!pair_of(PL_A1.C_, PL_A2.C_, p)) return false;
    const RegionContact* c = p.s.table->find(p.i, p.j);
    if (!c) return false;
    const bool first_is_a = p.i < p.j;
    const RegionData &r1 = p.s.scene->region_data(p.i), &r2 = p.s.scene->region_data(p.j);
    const EdgeShape e = edge_shape(as_double(first_is_a ? c->near_a : c->near_b), as_double(r1.normal),
                                   as_double(first_is_a ? c->near_b : c->near_a), as_double(r2.normal));
    return PL_A3.unify_term(PlCompound(
        "shape", PlTermv(PlTerm_float(e.elevation_ab), PlTerm_float(e.elevation_ba), PlTerm_float(e.angle))));
  });
}

// adjacency_flush_native: forget every scene's table.
PREDICATE(adjacency_flush_native, 0) {
  adjacency_cache().flush();
  last_scene.forget();
  return true;
}

// adjacency_statistics_native(-Computed, -Held): tables computed since the
// library was loaded, and tables held now.
PREDICATE(adjacency_statistics_native, 2) {
  return PL_A1.unify_integer(adjacency_cache().computed()) && PL_A2.unify_integer(long(adjacency_cache().size()));
}
