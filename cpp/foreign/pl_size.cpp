// Size predicates of plocrl4pl (lever 2 of the ablation): a region's or region
// set's OBB extents, area and region count (size_features.hpp), raw or
// binned, for library(plocrl/size). Registered in module
// plocrl_size_native (size_native.pl).
//
// Cache: the sizes of each loaded scene are kept beside it, keyed by its
// SceneData and held only while the scene cache keeps that SceneData
// (a weak reference), so a flush, an eviction or a re-registration drops
// them as well; SceneData itself is not touched.

#define PROLOG_MODULE "plocrl_size_native"

#include "errors_pl.hpp"
#include "region_term.hpp"
#include "terms_pl.hpp"
#include "remembered_scene.hpp"
#include "scene_cache.hpp"
#include "size_table.hpp"

#include "size_features.hpp"

#include <SWI-cpp2.h>

#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;
using namespace plocrl::foreign;

namespace {

// The sizes of one scene's regions (each computed on its first query) and
// of the region sets asked about.
struct SceneSizes {
  explicit SceneSizes(const std::shared_ptr<SceneData>& scene)
      : owner(scene), once(new std::once_flag[scene->region_count()]), regions(scene->region_count()) {}
  std::weak_ptr<SceneData> owner;
  std::unique_ptr<std::once_flag[]> once;
  std::vector<RegionSize> regions;
  std::mutex set_mutex;
  std::map<std::vector<std::size_t>, SetSize> sets;
};

std::atomic<long> regions_computed{0}, sets_computed{0};

// SceneData -> its sizes. Entries whose scene has gone are swept now and
// then (a run over 400 scenes keeps at most the cache's scenes alive).
std::mutex registry_mutex;
std::map<const SceneData*, std::shared_ptr<SceneSizes>> registry;
std::size_t inserts_since_sweep = 0;

std::shared_ptr<SceneSizes> sizes_of_scene(const std::shared_ptr<SceneData>& scene) {
  std::lock_guard<std::mutex> lock(registry_mutex);
  auto it = registry.find(scene.get());
  // The same address may be a new SceneData after the old one was freed.
  if (it != registry.end() && it->second->owner.lock() == scene) return it->second;
  auto sizes = std::make_shared<SceneSizes>(scene);
  registry[scene.get()] = sizes;
  if (++inserts_since_sweep >= 64) {
    inserts_since_sweep = 0;
    for (auto i = registry.begin(); i != registry.end();) i = i->second->owner.expired() ? registry.erase(i) : ++i;
  }
  return sizes;
}

// Each thread remembers its last scene with its sizes (remembered_scene.hpp).
thread_local RememberedScene<std::shared_ptr<SceneSizes>> last_scene;

struct SceneRef {
  std::shared_ptr<SceneData> scene;
  std::shared_ptr<SceneSizes> sizes;
};

SceneRef scene_of(atom_t id) {
  if (std::shared_ptr<SceneData> scene = last_scene.recall(id)) return {scene, last_scene.derived()};
  std::shared_ptr<SceneData> scene = SceneCache::instance().get(atom_string(id));
  std::shared_ptr<SceneSizes> sizes = sizes_of_scene(scene);
  last_scene.remember(id, scene, sizes);
  return {scene, sizes};
}

const RegionSize& region_size_of(const SceneRef& s, std::size_t i) {
  // call_once: a throwing region_size leaves the flag unset, so the next
  // query raises the same error.
  std::call_once(s.sizes->once[i], [&] {
    s.sizes->regions[i] = region_size(s.scene->region_data(i).points);
    ++regions_computed;
  });
  return s.sizes->regions[i];
}

}  // namespace

const RegionSize& plocrl::foreign::scene_region_size(const std::shared_ptr<SceneData>& scene, std::size_t i) {
  if (i >= scene->region_count()) throw std::out_of_range("scene_region_size: no such region");
  return region_size_of({scene, sizes_of_scene(scene)}, i);
}

namespace {

SetSize set_size_of(const SceneRef& s, const std::vector<std::size_t>& indices) {
  {
    std::lock_guard<std::mutex> lock(s.sizes->set_mutex);
    auto it = s.sizes->sets.find(indices);
    if (it != s.sizes->sets.end()) return it->second;
  }
  std::vector<const std::vector<Point>*> parts;
  std::vector<RegionSize> sizes;
  for (std::size_t i : indices) {
    parts.push_back(&s.scene->region_data(i).points);
    sizes.push_back(region_size_of(s, i));
  }
  const SetSize out = set_size(parts, sizes);
  std::lock_guard<std::mutex> lock(s.sizes->set_mutex);
  if (s.sizes->sets.emplace(indices, out).second) ++sets_computed;
  return out;
}

// A region set: its scene and 0-based indices. False for a list that mixes
// scenes; errors as region_parts for an element, instantiation_error for a
// partial list, type_error(list, Set) for a non-list,
// domain_error(non_empty_list, []) for [].
bool parse_set(term_t set, atom_t& scene, std::vector<long>& numbers) {
  term_t tail = PL_copy_term_ref(set), head = PL_new_term_ref();
  scene = 0;
  numbers.clear();
  bool mixed = false;
  std::size_t step = 0;
  while (PL_get_list(tail, head, tail)) {
    check_cycle_at(++step, set);
    atom_t a;
    long n;
    region_parts(head, a, n);
    if (scene == 0) scene = a;
    else if (a != scene) mixed = true;
    numbers.push_back(n);
  }
  if (PL_is_variable(tail)) instantiation_error();
  if (!PL_get_nil(tail)) throw PlTypeError("list", PlTerm_term_t(set));
  if (numbers.empty()) throw PlDomainError("non_empty_list", PlTerm_term_t(set));
  return !mixed;
}

enum class Which { d1, d2, d3, area, count };

Which which_of(term_t t, bool set) {
  static const atom_t d1 = PL_new_atom("d1"), d2 = PL_new_atom("d2"), d3 = PL_new_atom("d3"),
                      area = PL_new_atom("area"), count = PL_new_atom("count");
  atom_t a;
  if (PL_is_variable(t)) instantiation_error();
  if (!PL_get_atom(t, &a)) throw PlTypeError("atom", PlTerm_term_t(t));
  if (a == d1) return Which::d1;
  if (a == d2) return Which::d2;
  if (a == d3) return Which::d3;
  if (a == area) return Which::area;
  if (set && a == count) return Which::count;
  throw PlDomainError(set ? "set_size" : "region_size", PlTerm_term_t(t));
}

// Values as the learner sees them: lengths rounded to the millimetre and
// areas to 0.1 cm² (1e-5 m²), so that a learned threshold reads
// `lteq(B, 0.235)` and not `lteq(B, 0.23487361669540405)`. Both are well
// below the sensor's noise at a metre.
// Divided by the inverse unit (an exact integer), so the result is the
// double nearest to the decimal and prints short (0.00014, not
// 0.00014000000000000001).
double rounded(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }

double value_of(const Eigen::Vector3d& extents, double area, Which w) {
  switch (w) {
    case Which::d1: return rounded(extents(0), 1e3);
    case Which::d2: return rounded(extents(1), 1e3);
    case Which::d3: return rounded(extents(2), 1e3);
    case Which::area: return rounded(area, 1e5);
    case Which::count: break;
  }
  throw std::invalid_argument("size value");
}

// The bin atoms, made once.
struct BinAtoms {
  std::vector<atom_t> length, area;
};
const BinAtoms& bin_atoms() {
  static const BinAtoms atoms = [] {
    BinAtoms b;
    for (const std::string& s : length_bin_names()) b.length.push_back(PL_new_atom(s.c_str()));
    for (const std::string& s : area_bin_names()) b.area.push_back(PL_new_atom(s.c_str()));
    return b;
  }();
  return atoms;
}

// Bin against the answer: unified when unbound; when bound and not the
// answer, fails for a bin of the type, raises type_error(Type, Bin) for a
// non-atom and domain_error(Type, Bin) for another atom.
bool answer_bin(term_t bin, Which w, const Eigen::Vector3d& extents, double area) {
  const bool is_area = w == Which::area;
  const std::vector<atom_t>& atoms = is_area ? bin_atoms().area : bin_atoms().length;
  const std::size_t k = is_area ? area_bin(area) : length_bin(extents(int(w)));
  if (PL_unify_atom(bin, atoms[k])) return true;
  const char* type = is_area ? "area_bin" : "size_bin";
  atom_t a;
  if (!PL_get_atom(bin, &a)) throw PlTypeError(type, PlTerm_term_t(bin));
  for (atom_t b : atoms)
    if (b == a) return false;
  throw PlDomainError(type, PlTerm_term_t(bin));
}

std::vector<std::size_t> set_indices(atom_t id, const SceneData& scene, const std::vector<long>& numbers) {
  std::vector<std::size_t> out;
  out.reserve(numbers.size());
  for (long n : numbers) out.push_back(region_index(id, scene, n));
  return out;
}

// The size of a region term (errors as region_parts and region_index); s
// holds its scene, so the size stays valid while s lives.
const RegionSize& region_term_size(term_t region, SceneRef& s) {
  atom_t id;
  long n;
  region_parts(region, id, n);
  s = scene_of(id);
  return region_size_of(s, region_index(id, *s.scene, n));
}

}  // namespace

// size_region_native(+Which, +Region, ?Value): Which d1, d2, d3 (metres) or
// area (m²), rounded as value_of says.
PREDICATE(size_region_native, 3) {
  return translate_errors([&]() -> foreign_t {
    const Which w = which_of(PL_A1.C_, false);
    SceneRef s;
    const RegionSize& r = region_term_size(PL_A2.C_, s);
    return PL_unify_float(PL_A3.C_, value_of(r.extents, r.area, w));
  });
}

// size_region_bin_native(+Which, +Region, ?Bin)
PREDICATE(size_region_bin_native, 3) {
  return translate_errors([&]() -> foreign_t {
    const Which w = which_of(PL_A1.C_, false);
    SceneRef s;
    const RegionSize& r = region_term_size(PL_A2.C_, s);
    return answer_bin(PL_A3.C_, w, r.extents, r.area);
  });
}

// size_set_native(+Which, +Set, ?Value): Which d1, d2, d3, area or count
// (an integer). Fails for a set that mixes scenes.
PREDICATE(size_set_native, 3) {
  return translate_errors([&]() -> foreign_t {
    const Which w = which_of(PL_A1.C_, true);
    atom_t id;
    std::vector<long> numbers;
    if (!parse_set(PL_A2.C_, id, numbers)) return false;
    const SceneRef s = scene_of(id);
    const std::vector<std::size_t> indices = set_indices(id, *s.scene, numbers);
    if (w == Which::count) return PL_unify_int64(PL_A3.C_, std::int64_t(indices.size()));
    const SetSize z = set_size_of(s, indices);
    return PL_unify_float(PL_A3.C_, value_of(z.extents, z.area, w));
  });
}

// size_set_bin_native(+Which, +Set, ?Bin): Which d1, d2, d3 or area.
PREDICATE(size_set_bin_native, 3) {
  return translate_errors([&]() -> foreign_t {
    const Which w = which_of(PL_A1.C_, false);
    atom_t id;
    std::vector<long> numbers;
    if (!parse_set(PL_A2.C_, id, numbers)) return false;
    const SceneRef s = scene_of(id);
    const SetSize z = set_size_of(s, set_indices(id, *s.scene, numbers));
    return answer_bin(PL_A3.C_, w, z.extents, z.area);
  });
}

// size_bin_names_native(-LengthBins, -AreaBins), smallest first.
PREDICATE(size_bin_names_native, 2) {
  PlTerm_tail l(PL_A1), a(PL_A2);
  for (atom_t b : bin_atoms().length) PlCheck(l.append(PlTerm_atom(b)));
  for (atom_t b : bin_atoms().area) PlCheck(a.append(PlTerm_atom(b)));
  return l.close() && a.close();
}

// size_statistics_native(-RegionsComputed, -SetsComputed): over all scenes
// since the library was loaded (tests check laziness with it).
PREDICATE(size_statistics_native, 2) {
  return PL_A1.unify_integer(regions_computed.load()) && PL_A2.unify_integer(sets_computed.load());
}
