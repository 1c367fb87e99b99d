// Curved-primitive predicates of plocrl4pl (lever 3 of the ablation): whether a
// region lies on a fitted cylinder or sphere, its radius, and the angle
// between a cylinder's axis and another region's normal. The documented
// predicates are in library(plocrl/curved). Registered in module
// plocrl_curved_native (curved_native.pl).
//
// Cache: a disk-backed SceneData keeps a region's points but not the
// frame's normals or the points no region took, which the smooth
// components need (curved_surfaces.hpp). So the first curved query on a
// scene whose disk cache file holds no curved summary loads its file once
// more (scene_grid.hpp), estimates its normals with the same options,
// fits, and writes the summary into the scene's disk cache file
// (curved_summary.hpp), so that the next process, or this one after a
// flush, reads it with the segmentation. A scene with no disk cache file
// (the disk cache off, as for a classifier's frames) kept its
// segmentation's cloud and normals (segmented_frame.hpp) and gets a lazy
// summary made of them: the components under a region are found, split
// and fitted as queries reach it (lazy_curved_scene.hpp), with the same
// answers. Here only the summary is kept, per scene id, tied
// to the SceneData it was made for: a flush, eviction or re-registration
// makes a new SceneData and the next query takes its stored summary or
// recomputes; the summaries of scenes gone are dropped as the next one
// is kept.

#define PROLOG_MODULE "plocrl_curved_native"

// The core's headers first: SWI-cpp2.h defines macros (A1, ...) that
// OpenCV's and Eigen's templates would meet otherwise.
#include "binning.hpp"
#include "curved_surfaces.hpp"
#include "frame.hpp"
#include "normals.hpp"
#include "segment.hpp"

#include "curved_summary.hpp"
#include "errors_pl.hpp"
#include "region_term.hpp"
#include "remembered_scene.hpp"
#include "scene_cache.hpp"
#include "scene_grid.hpp"
#include "terms_pl.hpp"

#include <SWI-cpp2.h>

#include <atomic>
#include <iterator>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

using namespace plocrl;
using namespace plocrl::foreign;

namespace {

struct Entry {
  std::weak_ptr<SceneData> data;
  std::shared_ptr<const CurvedSummary> summary;
};

std::mutex cache_mutex;
std::unordered_map<std::string, Entry> cache;
std::atomic<long> scenes_computed{0};

// The frame's grid, each cached region's place in it and its normals
// (scene_grid.hpp: the segmentation's, kept with a scene that lives only
// in memory, else loaded and estimated again with the scene's options).
std::shared_ptr<const CurvedSummary> compute(const std::string& id, const SceneData& data, bool lazy) {
  SceneGrid grid = scene_grid(id, data);
  const OrganizedCloud& cloud = *grid.cloud;
  const std::vector<Point>& normals = grid_normals(grid);
  const double delta = grid_delta(grid);
  auto out = std::make_shared<const CurvedSummary>(
      lazy ? curved_summary_lazy(grid.cloud, grid.normals, std::move(grid.regions), delta)
           : curved_summary(cloud, normals, grid.regions, delta));
  ++scenes_computed;
  return out;
}

// The curved summary of scene id, computed on first use.
std::shared_ptr<const CurvedSummary> summary_of(atom_t id_atom) {
  // Each thread remembers its last scene with its summary (remembered_scene.hpp).
  thread_local RememberedScene<std::shared_ptr<const CurvedSummary>> last;
  if (last.recall(id_atom)) return last.derived();
  last.forget();  // not to hold a scene gone (a lazy summary keeps its frame) while this one is made

  const std::string id = atom_string(id_atom);
  std::shared_ptr<SceneData> data = SceneCache::instance().get(id);
  std::shared_ptr<const CurvedSummary> summary;
  {
    std::lock_guard<std::mutex> lock(cache_mutex);
    auto it = cache.find(id);
    if (it != cache.end() && it->second.data.lock() == data) summary = it->second.summary;
  }
  if (!summary) {
    summary = data->stored_curved();
    if (!summary) {
      // A summary that goes to the scene's disk cache file is made whole;
      // one that lives only in memory fits its components as asked.
      SceneCache& scenes = SceneCache::instance();
      const bool stored = scenes.disk_backed(id, *data);
      summary = compute(id, *data, !stored);
      if (stored) scenes.store_curved(id, *data, *summary);
    }
    std::lock_guard<std::mutex> lock(cache_mutex);
    // A summary of a scene gone (unregistered, flushed, re-registered) is
    // never given out again; a lazy one keeps its frame (some 10 MB on a
    // full frame), so a classifier's stream of frames would pile them up.
    for (auto it = cache.begin(); it != cache.end();)
      it = it->second.data.expired() ? cache.erase(it) : std::next(it);
    cache[id] = Entry{data, summary};
  }
  last.remember(id_atom, data, summary);
  return summary;
}

struct RegionQuery {
  std::shared_ptr<const CurvedSummary> summary;
  std::size_t index;
  atom_t id;
  const SurfaceFit* fit() const { return summary->region_fit(index); }
};

RegionQuery region_query(const PlTerm& region) {
  atom_t id;
  long n;
  region_parts(region.C_, id, n);
  RegionQuery q{summary_of(id), 0, id};
  if (n < 1 || std::size_t(n) > q.summary->region_count())
    throw UnknownRegion(atom_string(id), n, q.summary->region_count());
  q.index = std::size_t(n - 1);
  return q;
}

SurfaceKind kind_of(const RegionQuery& q) {
  const SurfaceFit* f = q.fit();
  return f ? f->kind : SurfaceKind::none;
}

// The radius bins, centimetres: [1, 2), [2, 3), [3, 4), [4, 5), [5, 7),
// [7, 10), [10, 25] (the fits' valid radii, CurvedParams); 1 cm steps where
// the household objects are (mugs, bottles, cans, balls: 3-5 cm).
const std::vector<std::pair<double, const char*>>& radius_bins() {
  static const std::vector<std::pair<double, const char*>> bins = {
      {2, "1-2 cm"}, {3, "2-3 cm"}, {4, "3-4 cm"}, {5, "4-5 cm"}, {7, "5-7 cm"}, {10, "7-10 cm"}, {1e9, "10-25 cm"}};
  return bins;
}

const char* radius_bin(double radius_m) {
  const double cm = radius_m * 100;
  for (const auto& [upper, name] : radius_bins())
    if (cm < upper) return name;
  return radius_bins().back().second;
}

double curved_radius(const SurfaceFit& f) {
  return f.kind == SurfaceKind::cylinder ? f.cylinder->radius : f.sphere->radius;
}

}  // namespace

// curved_kind_native(+Region, -Kind): none, plane, cylinder or sphere, the
// kind of the fitted surface the region lies on (none: no fitted surface).
PREDICATE(curved_kind_native, 2) {
  return translate_errors([&]() -> foreign_t {
    const RegionQuery q = region_query(PL_A1);
    return PL_A2.unify_atom(surface_kind_name(kind_of(q)));
  });
}

// curved_radius_bin_native(+Region, ?Bin): fails unless the region lies on
// a cylinder or sphere.
PREDICATE(curved_radius_bin_native, 2) {
  return translate_errors([&]() -> foreign_t {
    const RegionQuery q = region_query(PL_A1);
    const SurfaceKind k = kind_of(q);
    if (k != SurfaceKind::cylinder && k != SurfaceKind::sphere) return false;
    return PL_A2.unify_atom(radius_bin(curved_radius(*q.fit())));
  });
}

// curved_radius_bins_native(-Names): the radius bins, smallest first.
PREDICATE(curved_radius_bins_native, 1) {
  PlTerm_tail list(PL_A1);
  for (const auto& bin : radius_bins()) PlCheck(list.append(PlTerm_atom(bin.second)));
  return list.close();
}

// curved_value_native(+Region, +Name, -Value): radius, rms, coverage
// (degrees), length (cylinder), axis_x/y/z (cylinder), points of the
// region's fitted cylinder or sphere; plane_rms of any fitted surface.
// Fails where the value does not exist.
PREDICATE(curved_value_native, 3) {
  return translate_errors([&]() -> foreign_t {
    const RegionQuery q = region_query(PL_A1);
    const std::string name = atom_text(PL_A2);
    const SurfaceFit* f = q.fit();
    if (!f) return false;
    if (name == "plane_rms") return PL_unify_float(PL_A3.C_, f->plane.rms);
    if (f->kind == SurfaceKind::cylinder) {
      const CylinderFit& c = *f->cylinder;
      if (name == "radius") return PL_unify_float(PL_A3.C_, c.radius);
      if (name == "rms") return PL_unify_float(PL_A3.C_, c.rms);
      if (name == "coverage") return PL_unify_float(PL_A3.C_, c.coverage_deg);
      if (name == "normal_deviation") return PL_unify_float(PL_A3.C_, c.normal_deviation_deg);
      if (name == "length") return PL_unify_float(PL_A3.C_, c.length);
      if (name == "axis_x") return PL_unify_float(PL_A3.C_, c.axis.x());
      if (name == "axis_y") return PL_unify_float(PL_A3.C_, c.axis.y());
      if (name == "axis_z") return PL_unify_float(PL_A3.C_, c.axis.z());
    } else if (f->kind == SurfaceKind::sphere) {
      const SphereFit& s = *f->sphere;
      if (name == "radius") return PL_unify_float(PL_A3.C_, s.radius);
      if (name == "rms") return PL_unify_float(PL_A3.C_, s.rms);
      if (name == "coverage") return PL_unify_float(PL_A3.C_, s.coverage_deg);
      if (name == "normal_deviation") return PL_unify_float(PL_A3.C_, s.normal_deviation_deg);
    }
    static const char* const known[] = {"plane_rms", "radius", "rms", "coverage", "normal_deviation",
                                        "length",    "axis_x", "axis_y", "axis_z"};
    for (const char* k : known)
      if (name == k) return false;
    throw PlDomainError("curved_value", PL_A2);
  });
}

// curved_axis_angle_native(+Cylinder, +Plane, -Degrees): the angle in
// [0, 90] between the axis of the cylinder Cylinder lies on and the normal
// of region Plane (an axis has no sign). Fails unless Cylinder lies on a
// cylinder, Plane is another region of the same scene and not on that
// cylinder.
static bool axis_angle(const PlTerm& cylinder, const PlTerm& plane, double& degrees) {
  const RegionQuery c = region_query(cylinder);
  const RegionQuery p = region_query(plane);
  if (c.id != p.id || c.index == p.index || kind_of(c) != SurfaceKind::cylinder) return false;
  if (c.summary->surface_of(c.index) == p.summary->surface_of(p.index)) return false;
  const Eigen::Vector3d n = p.summary->region_normals[p.index].cast<double>().normalized();
  const double cosine = std::min(1.0, std::abs(c.fit()->cylinder->axis.dot(n)));
  degrees = std::acos(cosine) * 180.0 / 3.14159265358979323846;
  return true;
}

PREDICATE(curved_axis_angle_native, 3) {
  return translate_errors([&]() -> foreign_t {
    double degrees;
    return axis_angle(PL_A1, PL_A2, degrees) && PL_unify_float(PL_A3.C_, degrees);
  });
}

// curved_axis_angle_bin_native(+Cylinder, +Plane, ?Bin): the same angle in
// the paper's angle bins (binning.hpp).
PREDICATE(curved_axis_angle_bin_native, 3) {
  return translate_errors([&]() -> foreign_t {
    double degrees;
    if (!axis_angle(PL_A1, PL_A2, degrees)) return false;
    const std::string bin = angle_bin(degrees);
    return PL_unify_chars(PL_A3.C_, PL_ATOM | REP_UTF8, bin.size(), bin.data());
  });
}

// curved_set_has_native(+Set, +Kind): some region of the list lies on a
// surface of Kind (cylinder or sphere). A list of several scenes' regions
// is checked region by region.
PREDICATE(curved_set_has_native, 2) {
  return translate_errors([&]() -> foreign_t {
    const std::string kind = atom_text(PL_A2);
    SurfaceKind want;
    if (kind == "cylinder") want = SurfaceKind::cylinder;
    else if (kind == "sphere") want = SurfaceKind::sphere;
    else throw PlDomainError("curved_kind", PL_A2);
    PlTerm tail(PL_A1.copy_term_ref());
    PlTerm_var head;
    require_acyclic(PL_A1.C_);   // it may stop at the first match: check first
    while (PL_get_list(tail.C_, head.C_, tail.C_))
      if (kind_of(region_query(head)) == want) return true;
    if (PL_is_variable(tail.C_)) instantiation_error();
    if (!PL_get_nil(tail.C_)) throw PlTypeError("list", PL_A1);
    return false;
  });
}

// curved_flush_native: forget every scene's curved summary.
PREDICATE(curved_flush_native, 0) {
  std::lock_guard<std::mutex> lock(cache_mutex);
  cache.clear();
  return true;
}

// curved_statistics_native(-Computed, -Cached): scenes whose curved summary
// was computed since load, and summaries held now.
PREDICATE(curved_statistics_native, 2) {
  std::lock_guard<std::mutex> lock(cache_mutex);
  return PL_A1.unify_integer(scenes_computed.load()) && PL_A2.unify_integer(long(cache.size()));
}
