// The segmentation's grid for interactive pages (the workbench of
// library(plocrl/serve)): which region each grid pixel belongs to, and a
// grey picture of the frame's depth at the label picture's scale, so a page
// can show both side by side and tell the region under the pointer.
//
// Like render_scene_native, the frame is segmented again (the scene cache
// keeps points, not grid pixels) and the region count is checked against
// the cached segmentation's. Registered in module plocrl_grid_native
// (grid_native.pl).

#define PROLOG_MODULE "plocrl_grid_native"

#include "errors_pl.hpp"
#include "resegment.hpp"
#include "terms_pl.hpp"

#include "render.hpp"

#include <SWI-cpp2.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace plocrl;
using namespace plocrl::foreign;

namespace {

// Grey levels of depth: near is bright (255), far dark (48); no reading black.
cv::Mat depth_picture(const OrganizedCloud& cloud, int scale) {
  float zmin = std::numeric_limits<float>::max(), zmax = std::numeric_limits<float>::lowest();
  for (const Point& p : cloud.points)
    if (is_valid(p)) {
      zmin = std::min(zmin, float(p.z()));
      zmax = std::max(zmax, float(p.z()));
    }
  const float span = zmax > zmin ? zmax - zmin : 1.0f;
  cv::Mat grid(cloud.height, cloud.width, CV_8UC1, cv::Scalar(0));
  for (int row = 0; row < cloud.height; ++row)
    for (int col = 0; col < cloud.width; ++col) {
      const Point& p = cloud.at(col, row);
      if (is_valid(p)) grid.at<unsigned char>(row, col) = (unsigned char)(255 - 207 * (float(p.z()) - zmin) / span);
    }
  cv::Mat big;
  cv::resize(grid, big, cv::Size(cloud.width * scale, cloud.height * scale), 0, 0, cv::INTER_NEAREST);
  cv::Mat bgr;
  cv::cvtColor(big, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

}  // namespace

// scene_grid_native(+Id, +DepthFile, -Width, -Height, -Scale, -Runs):
// Width x Height the grid of the scene's organized cloud, Scale the label
// picture's enlargement (label_picture_scale), Runs the grid row-major as
// Label-Count pairs (Label the 1-based region number, 0 for a valid point
// in no region, -1 for no reading); DepthFile gets the depth picture,
// Width*Scale x Height*Scale, written atomically.
PREDICATE(scene_grid_native, 6) {
  return translate_errors([&] {
    const std::string id = atom_text(PL_A1);
    const std::string file = text_of(PL_A2);
    const Resegmented again = segment_again(id, {}, "scene_grid_native");
    const Segmentation& seg = again.seg;
    const OrganizedCloud& cloud = seg.cloud;
    std::vector<int> labels(cloud.size(), -1);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (cloud.valid(i)) labels[i] = 0;
    for (std::size_t r = 0; r < seg.regions.size(); ++r)
      for (int i : seg.regions[r].indices)
        if (i >= 0 && std::size_t(i) < labels.size()) labels[std::size_t(i)] = int(r) + 1;
    const int scale = label_picture_scale(cloud.width);
    write_png(file, depth_picture(cloud, scale));

    PlTerm_tail runs(PL_A6);
    std::size_t i = 0;
    while (i < labels.size()) {
      std::size_t j = i;
      while (j < labels.size() && labels[j] == labels[i]) ++j;
      PlCheck(runs.append(PlCompound("-", PlTermv(PlTerm_integer(labels[i]), PlTerm_integer(long(j - i))))));
      i = j;
    }
    return PL_A3.unify_integer(cloud.width) && PL_A4.unify_integer(cloud.height) &&
           PL_A5.unify_integer(scale) && runs.close();
  });
}
