#pragma once
// Regions of a segmented scene assigned to the objects of its annotation:
// per-point labels of a labelled organized PCD (modified
// OSD), or pixel boxes (UW RGB-D Scenes' bboxes.csv).
//
// Grid: regions index the (possibly sub-sampled) cloud; grid point
// (c, r) is full-frame pixel (c * xstep, r * ystep), 0-based, as
// load_frame's subsample() keeps it.

#include "region.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace plocrl {

// The per-point labels of an organized PCD, row-major, one per point.
struct LabelGrid {
  int width = 0, height = 0;
  std::vector<std::int64_t> labels;
};

// Reads the field `label` (any integer type, or a float holding an integer)
// through PCL. Throws InputError naming the file: missing or unreadable
// file, unorganized cloud, no `label` field, a multi-count label field.
LabelGrid read_point_labels(const std::string& path);

// Where a region grid sits in the full frame.
struct GridPlacement {
  int xstep = 1, ystep = 1;
  int col_offset = 0, row_offset = 0;  // full-frame pixel of grid point (0, 0), 0-based
};

// The object of each region: the object (label / divisor) that holds most
// of its points, ties to the smaller object; -1 for a region whose points
// all carry label 0 ("no reading"). Points labelled 0 do not vote. Throws
// std::invalid_argument for divisor < 1, or a region point outside the
// label grid (grid_width is the width of the regions' grid).
std::vector<int> region_majority_objects(const std::vector<Region>& regions, int grid_width,
                                         const LabelGrid& labels, const GridPlacement& placement = GridPlacement(),
                                         int divisor = 10);

// A box in full-frame pixels, 1-based and inclusive (as bboxes.csv).
struct PixelBox {
  int top = 0, bottom = 0, left = 0, right = 0;
};

// The box of each region: the index of the box holding most of its pixels
// when that box holds more than half of them (ties to the earlier box),
// else -1. Throws std::invalid_argument for grid_width < 1 or a box with
// top > bottom or left > right.
std::vector<int> region_majority_boxes(const std::vector<Region>& regions, int grid_width,
                                       const std::vector<PixelBox>& boxes,
                                       const GridPlacement& placement = GridPlacement());

}  // namespace plocrl
