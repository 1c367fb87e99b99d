// Explanation pictures of plocrl4pl (used by library(plocrl/classify) and
// library(plocrl/report) through library(plocrl/render)): a registered
// scene's segmentation drawn with some regions highlighted and their hulls
// and OBBs outlined (render_overlay.hpp).
//
// The picture needs each region's grid pixels, which the scene cache does
// not keep (it keeps points, for the features): the scene's frame is
// segmented again with the same options, which gives the same regions, and
// the region count is checked against the cached segmentation's.
// Registered in module plocrl_render_native (render_native.pl).

#define PROLOG_MODULE "plocrl_render_native"

#include "errors_pl.hpp"
#include "resegment.hpp"
#include "scene_cache.hpp"
#include "terms_pl.hpp"

#include "pipeline.hpp"
#include "render.hpp"
#include "render_boxes.hpp"
#include "render_caption.hpp"
#include "render_overlay.hpp"

#include <SWI-cpp2.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace plocrl;
using namespace plocrl::foreign;

namespace {

// Caption lines (atoms or strings) from a list.
std::vector<std::string> caption_of(const PlTerm& list) {
  std::vector<std::string> caption;
  PlTerm_tail lines(list);
  PlTerm_var line;
  while (lines.next(line)) caption.push_back(text_of(line));
  return caption;
}

}  // namespace

// render_scene_native(+Id, +Highlight, +Outline, +Caption, +MaxWidth, +File):
// Highlight a list of region numbers ([] = all, none dimmed), Outline
// true/false (hulls and OBBs of the highlighted regions), Caption a list of
// lines (atoms or strings) written below the picture, MaxWidth the widest
// picture in pixels (0: as rendered), shrunk before the caption is added
// so the text stays sharp.
PREDICATE(render_scene_native, 6) {
  return translate_errors([&] {
    const std::string id = atom_text(PL_A1);
    OverlayOptions overlay;
    require_acyclic(PL_A2.C_);
    PlTerm_tail list(PL_A2);
    PlTerm_var item;
    while (list.next(item)) overlay.highlight.push_back(int(integer_of(item)));
    int outline = 0;
    PlCheck(PL_get_bool_ex(PL_A3.C_, &outline));
    overlay.hulls = overlay.obbs = outline != 0;
    const std::vector<std::string> caption = caption_of(PL_A4);
    const long max_width = integer_of(PL_A5);
    if (max_width < 0) throw PlDomainError("picture_max_width", PL_A5);
    const std::string file = text_of(PL_A6);

    const Resegmented again = segment_again(id, overlay.highlight, "render_scene_native");
    const Segmentation& seg = again.seg;
    const PixelProjection projection = frame_projection(again.spec.file, again.options.frame, seg.cloud);
    const cv::Mat picture = render_overlay_picture(seg.cloud, seg.regions, projection, overlay);
    write_png(file, add_caption(shrink_to_width(picture, int(max_width)), caption));
    return true;
  });
}

// render_objects_native(+Id, +Objects, +Caption, +File): the picture of the
// objects found in scene Id (render_boxes.hpp), Objects a list of
// object(Regions, Label), Regions region numbers, Label an atom or string;
// Caption lines below it, as render_scene_native.
PREDICATE(render_objects_native, 4) {
  return translate_errors([&] {
    const std::string id = atom_text(PL_A1);
    std::vector<ObjectBox> objects;
    require_acyclic(PL_A2.C_);
    PlTerm_tail list(PL_A2);
    PlTerm_var item;
    while (list.next(item)) {
      if (!item.is_compound() || item.name() != PlAtom("object") || item.arity() != 2)
        throw PlTypeError("object(Regions, Label)", item);
      ObjectBox box;
      PlTerm regions = item[1];
      require_acyclic(regions.C_);
      PlTerm_tail rs(regions);
      PlTerm_var r;
      while (rs.next(r)) box.regions.push_back(int(integer_of(r)));
      box.label = text_of(item[2]);
      objects.push_back(std::move(box));
    }
    const std::vector<std::string> caption = caption_of(PL_A3);
    const std::string file = text_of(PL_A4);

    std::vector<int> named;
    for (const ObjectBox& o : objects) named.insert(named.end(), o.regions.begin(), o.regions.end());
    const Segmentation seg = segment_again(id, named, "render_objects_native").seg;
    write_png(file, add_caption(render_object_boxes(seg.cloud, seg.regions, objects), caption));
    return true;
  });
}
