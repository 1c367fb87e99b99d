#pragma once
// Label pictures of a segmentation (report Figure 4.2, legend of Figure 8.5):
// each region painted in its legend colour with its number written on it,
// and the colour legend (2 rows x 15 cells, numbered 1..30 as the regions
// of the .seg file) below.

#include "cloud.hpp"
#include "region.hpp"

#include <opencv2/core.hpp>
#include <array>
#include <string>
#include <vector>

namespace plocrl {

constexpr int legend_rows = 2;          // Figure 8.5: <Legend rows="2" cols="15"
constexpr int legend_columns = 15;      //   row_height="20" col_width="25"/>
constexpr int legend_cell_width = 25;   // pixels
constexpr int legend_cell_height = 20;  // pixels
constexpr int legend_size = legend_rows * legend_columns;  // 30 colours

// Colour of pixels with a valid point in no region, and of invalid pixels.
const cv::Vec3b unassigned_colour(64, 64, 64);  // BGR dark grey
const cv::Vec3b invalid_colour(0, 0, 0);        // BGR black

// The 30 legend colours, BGR, cell i of the legend (row i / 15, column i % 15).
// Our choice: greedy farthest-point selection in CIELAB from the 216 colours
// of the 6-level RGB cube (0, 51, ..., 255) with lightness L* >= 40, starting
// from black and the dark grey above, so consecutive numbers get very
// different colours and every colour stands out on the background. Smallest
// CIE76 distance between any two of the 32 colours: 27; in RGB: 51.
const std::array<cv::Vec3b, legend_size>& legend_colours();

// Region N (1-based) gets legend cell (N - 1) mod 30. Throws
// std::invalid_argument for N < 1.
cv::Vec3b region_colour(int number);

// The number written in legend cell `cell` (0..29): the region it colours,
// as the .seg file numbers regions ("1" for cell 0; regions 31, 61, ...
// share it). Throws std::invalid_argument outside 0..29.
std::string legend_cell_text(int cell);

// How much render_label_picture enlarges a grid of this width (nearest
// neighbour, integer factor) so the legend's 15 cells of 25 px fit under it:
// 1 for widths >= 375, e.g. 4 for a 100 px crop.
int label_picture_scale(int grid_width);

// A BGR picture (CV_8UC3) of the cloud's grid, enlarged by
// s = label_picture_scale(cloud.width): pixel (col, row) of the grid fills
// the s x s block at (s*col, s*row). Points of regions[N-1] take
// region_colour(N), valid points in no region unassigned_colour, invalid
// points invalid_colour; each region's number is written at its pixel
// centroid. The legend (2 x 15 cells of 25 x 20 px, each with
// legend_cell_text)
// fills the 40 rows appended below. Size: (s*height + 40) x (s*width).
// Throws std::invalid_argument for an empty or inconsistent cloud or a
// region index outside the grid.
cv::Mat render_label_picture(const OrganizedCloud& cloud, const std::vector<Region>& regions);

// `picture` scaled down (area averaging, aspect kept) to max_width pixels
// wide when it is wider; otherwise, or for max_width 0, a copy. For
// pictures sized for a page. Throws std::invalid_argument for an empty
// picture or a negative max_width.
cv::Mat shrink_to_width(const cv::Mat& picture, int max_width);

// Writes a PNG atomically (atomic_file.hpp), at zlib compression level 3
// (about half the size of OpenCV's default; render.cpp has the figures). Throws std::invalid_argument
// for an empty image, InputError(path, reason) when encoding or writing fails.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace plocrl
