// Scene registry, loading and cache predicates of plocrl4pl (used by
// library(plocrl/scenes) and library(plocrl/cache); validation of options
// happens in Prolog). Registered in module plocrl_scenes_native, exported by
// scenes_native.pl.

#define PROLOG_MODULE "plocrl_scenes_native"

#include "errors_pl.hpp"
#include "scene_blob.hpp"
#include "scene_cache.hpp"
#include "terms_pl.hpp"

#include "binning.hpp"
#include "scene_id.hpp"

#include <SWI-Stream.h>
#include <SWI-cpp2.h>

using namespace plocrl;
using namespace plocrl::foreign;

namespace {

bool is_default(const PlTerm& t) {
  static const atom_t default_atom = PL_new_atom("default");
  atom_t a;
  return PL_get_atom(t.C_, &a) && a == default_atom;
}

// scene_params(Camera, XStep, YStep, Loc, Mask, MaxRange, Angle,
//              DistanceThreshold, MinRegionBase, Smoothing, Preset,
//              NormalRadius, DistanceFactor), `default` = unset.
SceneOptions options_of(const PlTerm& params) {
  if (!PL_is_functor(params.C_, PL_new_functor(PL_new_atom("scene_params"), 13)))
    throw PlTypeError("scene_params", params);
  SceneOptions o;
  auto arg = [&](int i) { return params[size_t(i)]; };
  auto text = [&](int i, std::optional<std::string>& out) {
    if (!is_default(arg(i))) out = text_of(arg(i));
  };
  auto integer = [&](int i, std::optional<int>& out) {
    if (!is_default(arg(i))) out = int(integer_of(arg(i)));
  };
  auto number = [&](int i, std::optional<double>& out) {
    if (!is_default(arg(i))) {
      double v;
      PlCheck(PL_get_float_ex(arg(i).C_, &v));
      out = v;
    }
  };
  auto boolean = [&](int i, std::optional<bool>& out) {
    if (!is_default(arg(i))) {
      int v;
      PlCheck(PL_get_bool_ex(arg(i).C_, &v));
      out = v != 0;
    }
  };
  text(1, o.camera);
  integer(2, o.xstep);
  integer(3, o.ystep);
  text(4, o.loc);
  text(5, o.mask);
  number(6, o.max_range);
  number(7, o.angle);
  boolean(8, o.distance_threshold);
  number(9, o.min_region_base);
  boolean(10, o.smoothing);
  text(11, o.preset);
  integer(12, o.normal_radius);
  number(13, o.distance_factor);
  return o;
}

PlTerm params_of(const SceneOptions& o) {
  PlTermv args(13);
  auto put_default = [&](int i) { PlCheck(args[size_t(i)].unify_atom("default")); };
  auto text = [&](int i, const std::optional<std::string>& v) {
    if (v) PlCheck(unify_atom(args[size_t(i)], *v)); else put_default(i);
  };
  auto integer = [&](int i, const std::optional<int>& v) {
    if (v) PlCheck(PL_unify_integer(args[size_t(i)].C_, *v)); else put_default(i);
  };
  auto number = [&](int i, const std::optional<double>& v) {
    if (v) PlCheck(PL_unify_float(args[size_t(i)].C_, *v)); else put_default(i);
  };
  auto boolean = [&](int i, const std::optional<bool>& v) {
    if (v) PlCheck(PL_unify_bool(args[size_t(i)].C_, *v)); else put_default(i);
  };
  text(0, o.camera);
  integer(1, o.xstep);
  integer(2, o.ystep);
  text(3, o.loc);
  text(4, o.mask);
  number(5, o.max_range);
  number(6, o.angle);
  boolean(7, o.distance_threshold);
  number(8, o.min_region_base);
  boolean(9, o.smoothing);
  text(10, o.preset);
  integer(11, o.normal_radius);
  number(12, o.distance_factor);
  return PlCompound("scene_params", args);
}

bool unify_long(const PlTerm& t, long v) { return PL_unify_int64(t.C_, v); }

bool unify_atom_list(const PlTerm& t, const std::vector<std::string>& items) {
  PlTerm_tail tail(t);
  for (const std::string& s : items)
    if (!tail.append(atom_term(s))) return false;
  return tail.close();
}

}  // namespace

PREDICATE(scene_register_native, 3) {
  return translate_errors([&] {
    SceneSpec spec{atom_text(PL_A1), text_of(PL_A2), options_of(PL_A3)};
    core_options(spec);  // checks the camera name now, not at first use
    SceneCache::instance().register_scene(spec);
    return true;
  });
}

PREDICATE(scene_forget_native, 1) {
  return translate_errors([&] {
    SceneCache::instance().forget(atom_text(PL_A1));
    return true;
  });
}

PREDICATE(scene_spec_native, 3) {
  return translate_errors([&] {
    const SceneSpec spec = SceneCache::instance().spec(atom_text(PL_A1));
    return unify_atom(PL_A2, spec.file) && PL_A3.unify_term(params_of(spec.options));
  });
}

PREDICATE(scene_registered_native, 1) {
  return translate_errors([&] { return SceneCache::instance().registered(atom_text(PL_A1)); });
}

PREDICATE(scene_ids_native, 1) {
  return translate_errors([&] { return unify_atom_list(PL_A1, SceneCache::instance().ids()); });
}

PREDICATE(scene_load_native, 2) {
  return translate_errors([&] {
    const auto scene = SceneCache::instance().get(atom_text(PL_A1));
    return unify_long(PL_A2, long(scene->region_count()));
  });
}

// scene_input_default_native(+Id, -Kind, -MinRegionBase): the input kind of
// a registered scene (crop, full_frame, point_cloud) and the minimum region
// base its segmentation uses, for library(plocrl/scenes) to say the default.
PREDICATE(scene_input_default_native, 3) {
  return translate_errors([&] {
    const CoreOptions options = core_options(SceneCache::instance().spec(atom_text(PL_A1)));
    const char* kind = options.kind == InputKind::crop          ? "crop"
                       : options.kind == InputKind::point_cloud ? "point_cloud"
                                                                : "full_frame";
    return PL_A2.unify_atom(kind) && PL_unify_float(PL_A3.C_, options.params.min_region_size_base);
  });
}

PREDICATE(scene_blob_native, 2) {
  return translate_errors([&] {
    const std::string id = atom_text(PL_A1);
    SceneCache::instance().spec(id);  // a handle only for a registered scene
    return unify_scene_blob(PL_A2, id);
  });
}

PREDICATE(scene_blob_id_native, 2) {
  return translate_errors([&] { return unify_atom(PL_A2, scene_blob_id(PL_A1)); });
}

PREDICATE(scene_id_from_path_native, 2) {
  return translate_errors([&] { return unify_atom(PL_A2, scene_id_from_path(text_of(PL_A1))); });
}

PREDICATE(cache_set_size_native, 1) {
  return translate_errors([&] {
    const long n = integer_of(PL_A1);
    if (n < 1) throw PlDomainError("positive_integer", PL_A1);
    SceneCache::instance().set_capacity(std::size_t(n));
    return true;
  });
}

PREDICATE0(cache_flush_native) {
  return translate_errors([&] {
    SceneCache::instance().flush();
    return true;
  });
}

PREDICATE0(cache_reset_statistics_native) {
  return translate_errors([&] {
    SceneCache::instance().reset_statistics();
    return true;
  });
}

PREDICATE(cache_set_dir_native, 1) {
  return translate_errors([&] {
    SceneCache::instance().set_disk_dir(text_of(PL_A1));
    return true;
  });
}

PREDICATE(cache_dir_native, 1) {
  return translate_errors([&] { return unify_atom(PL_A1, SceneCache::instance().disk_dir()); });
}

PREDICATE(cache_clear_disk_native, 1) {
  return translate_errors([&] { return unify_long(PL_A1, long(SceneCache::instance().clear_disk())); });
}

// [Name(Value), ...] in a fixed order.
PREDICATE(cache_statistics_native, 1) {
  return translate_errors([&] {
    const CacheStatistics s = SceneCache::instance().statistics();
    PlTerm_tail tail(PL_A1);
    auto item = [&](const char* name, long value) {
      PlCheck(tail.append(PlCompound(name, PlTermv(PlTerm_integer(value)))));
    };
    item("capacity", long(s.capacity));
    item("scenes_in_memory", long(s.scenes_in_memory));
    item("registered", long(s.registered));
    item("hits", s.memory_hits);
    item("misses", s.memory_misses);
    item("disk_hits", s.disk_hits);
    item("disk_misses", s.disk_misses);
    item("disk_corrupt", s.disk_corrupt);
    item("disk_writes", s.disk_writes);
    item("disk_write_failures", s.disk_write_failures);
    item("loads", s.segmentations);
    item("evictions", s.evictions);
    item("curved_disk_hits", s.curved_disk_hits);
    item("curved_writes", s.curved_writes);
    item("regions_computed", s.regions_computed);
    item("pairs_computed", s.pairs_computed);
    item("directional_computed", s.directional_computed);
    item("sets_computed", s.sets_computed);
    PlCheck(tail.append(PlCompound("segment_ms", PlTermv(PlTerm_float(s.segment_ms)))));
    return tail.close();
  });
}

PREDICATE(angle_bin_names_native, 1) {
  return translate_errors([&] { return unify_atom_list(PL_A1, angle_bin_names()); });
}

PREDICATE(ratio_bin_names_native, 1) {
  return translate_errors([&] { return unify_atom_list(PL_A1, ratio_bin_names()); });
}
