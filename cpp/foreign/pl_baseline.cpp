// Foreign predicates of the non-relational baseline and of scene labelling
// from annotations, used by library(plocrl/baseline)
// and library(plocrl/scene_labels). Registered in module
// plocrl_baseline_native (baseline_native.pl).

#define PROLOG_MODULE "plocrl_baseline_native"

#include "errors_pl.hpp"
#include "scene_cache.hpp"
#include "scene_spec.hpp"
#include "terms_pl.hpp"

#include "depth_io.hpp"
#include "errors.hpp"
#include "descriptor.hpp"
#include "frame.hpp"
#include "input_file.hpp"
#include "pipeline.hpp"
#include "point_labels.hpp"
#include "svm_baseline.hpp"

#include <SWI-cpp2.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace plocrl;
using namespace plocrl::foreign;

namespace {

// The registered scene's segmentation, recomputed from its file and options
// (the cache keeps region points, not the grid indices and normals that the
// descriptor and the labels need). The region count is checked against the
// cached scene's, so labels always refer to the learner's regions.
struct SceneSegmentation {
  SceneSpec spec;
  CoreOptions options;
  Segmentation seg;
};

SceneSegmentation segment_scene(const std::string& id, bool check_cache) {
  SceneSegmentation s;
  s.spec = SceneCache::instance().spec(id);
  s.options = core_options(s.spec);
  s.seg = segment_file(s.spec.file, s.options.frame, s.options.normals, s.options.params);
  if (check_cache) {
    const std::size_t cached = SceneCache::instance().get(id)->region_count();
    if (cached != s.seg.regions.size())
      throw InputError(s.spec.file, "segmented again into " + std::to_string(s.seg.regions.size()) +
                                        " regions, but the scene cache holds " + std::to_string(cached) +
                                        " (stale disk cache?)");
  }
  return s;
}

// Where the scene's grid sits in its full frame: sub-sampling steps, and a
// depth crop's offset from its `_loc.txt` (as load_frame finds it).
GridPlacement placement_of(const SceneSegmentation& s) {
  GridPlacement g;
  g.xstep = s.options.frame.xstep;
  g.ystep = s.options.frame.ystep;
  std::string loc = s.options.frame.loc_path;
  if (loc.empty() && s.options.frame.find_companions && lower_extension(s.spec.file) != ".pcd") {
    const std::string companion = companion_paths(s.spec.file).loc;
    std::error_code ec;
    if (!companion.empty() && std::filesystem::exists(companion, ec)) loc = companion;
  }
  if (!loc.empty()) {
    const CropLocation c = read_crop_location(loc);
    g.col_offset = c.col - 1;
    g.row_offset = c.row - 1;
  }
  return g;
}

// The elements of a proper list, each read by element; a partial or
// improper list is a type error.
template <class T, class Element>
std::vector<T> list_of(const PlTerm& list, Element&& element) {
  std::vector<T> out;
  require_acyclic(list.C_);
  PlTerm_tail tail(list);
  PlTerm_var item;
  while (tail.next(item)) out.push_back(element(item));
  if (!PL_get_nil(tail.C_)) throw PlTypeError("list", list);
  return out;
}

std::vector<double> number_list(const PlTerm& list) {
  return list_of<double>(list, [](const PlTerm& item) {
    double v;
    PlCheck(PL_get_float_ex(item.C_, &v));
    return v;
  });
}

std::vector<int> integer_list(const PlTerm& list) {
  return list_of<int>(list, [](const PlTerm& item) { return int(integer_of(item)); });
}

std::vector<std::vector<double>> vector_list(const PlTerm& list) {
  return list_of<std::vector<double>>(list, number_list);
}

bool unify_numbers(const PlTerm& t, const std::vector<double>& values) {
  PlTerm_tail tail(t);
  for (double v : values)
    if (!tail.append(PlTerm_float(v))) return false;
  return tail.close();
}

bool unify_integers(const PlTerm& t, const std::vector<int>& values) {
  PlTerm_tail tail(t);
  for (int v : values)
    if (!tail.append(PlTerm_integer(v))) return false;
  return tail.close();
}

}  // namespace

// baseline_descriptor_native(+Id, -Vector): descriptor() of registered scene Id.
PREDICATE(baseline_descriptor_native, 2) {
  return translate_errors([&] {
    const SceneSegmentation s = segment_scene(atom_text(PL_A1), false);
    return unify_numbers(PL_A2, descriptor(s.seg.cloud, s.seg.normals, s.seg.regions));
  });
}

// baseline_descriptor_names_native(-Names)
PREDICATE(baseline_descriptor_names_native, 1) {
  return translate_errors([&] {
    PlTerm_tail tail(PL_A1);
    for (const std::string& n : descriptor_names())
      if (!tail.append(atom_term(n))) return false;
    return tail.close();
  });
}

// svm_classify_native(+TrainVectors, +TrainLabels, +FoldIds, +TestVectors,
//                     +Grid, -Predicted, -svm(C, Gamma, CvAccuracy, Folds))
// Labels and fold ids are integers; FoldIds may be []. Grid is `default`
// or grid(CValues, GammaValues).
PREDICATE(svm_classify_native, 7) {
  return translate_errors([&] {
    const auto train_x = vector_list(PL_A1);
    const auto train_y = integer_list(PL_A2);
    const auto folds = integer_list(PL_A3);
    const auto test_x = vector_list(PL_A4);
    SvmOptions options;
    static const functor_t grid2 = PL_new_functor(PL_new_atom("grid"), 2);
    if (PL_is_functor(PL_A5.C_, grid2)) {
      options.c_values = number_list(PL_A5[1]);
      options.gamma_values = number_list(PL_A5[2]);
    } else {
      atom_t a;
      if (!PL_get_atom(PL_A5.C_, &a) || a != PL_new_atom("default")) throw PlTypeError("svm_grid", PL_A5);
    }
    const SvmClassifier svm = SvmClassifier::train(train_x, train_y, folds, options);
    std::vector<int> predicted;
    predicted.reserve(test_x.size());
    for (const auto& v : test_x) predicted.push_back(svm.predict(v));
    const SvmChoice& c = svm.choice();
    const PlCompound choice("svm", PlTermv(PlTerm_float(c.c), PlTerm_float(c.gamma), PlTerm_float(c.cv_accuracy),
                                           PlTerm_integer(c.folds)));
    return unify_integers(PL_A6, predicted) && PL_A7.unify_term(choice);
  });
}

// region_objects_native(+Id, +Divisor, -Objects): per region in order, the
// majority object (label // Divisor) of the scene's labelled PCD, -1 = none.
PREDICATE(region_objects_native, 3) {
  return translate_errors([&] {
    const long divisor = integer_of(PL_A2);
    if (divisor < 1) throw PlDomainError("positive_integer", PL_A2);
    const SceneSegmentation s = segment_scene(atom_text(PL_A1), true);
    if (lower_extension(s.spec.file) != ".pcd")
      throw InputError(s.spec.file, "point labels need a labelled PCD file");
    const LabelGrid labels = read_point_labels(s.spec.file);
    return unify_integers(PL_A3, region_majority_objects(s.seg.regions, s.seg.cloud.width, labels,
                                                         placement_of(s), int(divisor)));
  });
}

// region_boxes_native(+Id, +Boxes, -Owners): Boxes a list of
// b(Top, Bottom, Left, Right) (1-based inclusive full-frame pixels); per
// region, the 0-based index of the box holding most of its pixels, -1 = none.
PREDICATE(region_boxes_native, 3) {
  return translate_errors([&] {
    std::vector<PixelBox> boxes;
    require_acyclic(PL_A2.C_);
    PlTerm_tail tail(PL_A2);
    PlTerm_var item;
    static const functor_t b4 = PL_new_functor(PL_new_atom("b"), 4);
    while (tail.next(item)) {
      if (!PL_is_functor(item.C_, b4)) throw PlTypeError("b/4", item);
      boxes.push_back({int(integer_of(item[1])), int(integer_of(item[2])), int(integer_of(item[3])),
                       int(integer_of(item[4]))});
    }
    if (!PL_get_nil(tail.C_)) throw PlTypeError("list", PL_A2);
    const SceneSegmentation s = segment_scene(atom_text(PL_A1), true);
    return unify_integers(PL_A3, region_majority_boxes(s.seg.regions, s.seg.cloud.width, boxes, placement_of(s)));
  });
}
