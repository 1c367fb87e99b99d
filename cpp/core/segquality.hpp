#pragma once
// Segmentation quality against ground truth: the measures of Hoover et al.
// 1996 ("An experimental comparison of range image segmentation
// algorithms", IEEE PAMI 18(7):673), section 3, plus the mean angle error
// between the normals of correctly detected regions and the true planes.
//
// Images are label grids of equal size: truth (0 = no ground truth) and
// machine (0 = in no region). Pixels whose truth label is 0 are left out
// entirely, so a truth region's size P_m and a machine region's size P_n
// count only pixels with ground truth (ours: a caller leaves out pixels
// without a reading by giving them truth 0, as simulate.hpp's
// reading_labels does).
//
// With O_mn the overlap of truth region m and machine region n and the
// tolerance T (0.5 < T <= 1; Hoover's usual 0.8):
// - correct detection: O_mn >= T P_m and O_mn >= T P_n;
// - over-segmentation: truth m and machine n_1..n_x (x >= 2), with
//   O_mn_i >= T P_n_i for every i and sum_i O_mn_i >= T P_m;
// - under-segmentation: machine n and truth m_1..m_x (x >= 2), with
//   O_m_i n >= T P_m_i for every i and sum_i O_m_i n >= T P_n;
// - missed: a truth region in none of these; noise: a machine region in none.
// Classification order (ours): correct detections first;
// a region in a correct detection takes part in no over- or
// under-segmentation; then over-, then under-segmentations among the rest.
// With T > 0.5 each region is in at most one correct detection.

#include "cloud.hpp"
#include "region.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace plocrl {

struct HooverResult {
  std::vector<std::pair<int, int>> correct;             // (truth, machine), by truth label
  std::vector<std::pair<int, std::vector<int>>> over;   // truth -> its machine regions
  std::vector<std::pair<int, std::vector<int>>> under;  // machine -> its truth regions
  std::vector<int> missed;                              // truth labels
  std::vector<int> noise;                               // machine labels
  std::map<int, std::size_t> truth_sizes, machine_sizes;  // P_m, P_n (pixels with truth)
};

// Throws std::invalid_argument for different sizes or T outside (0.5, 1].
HooverResult hoover_compare(const std::vector<int>& truth, const std::vector<int>& machine, double tolerance = 0.8);

// The mean, over correct detections, of the angle (degrees, 0..90: the sign
// of a normal is not compared) between the machine region's normal and its
// truth plane's; NaN when there is no correct detection with both normals.
double mean_angle_error_deg(const HooverResult& result, const std::map<int, Eigen::Vector3d>& truth_normals,
                            const std::map<int, Eigen::Vector3d>& machine_normals);

// Counts for a table row: how many truth regions of at least min_size
// pixels there are and how many of them are correctly detected.
struct DetectionRate {
  std::size_t truth_regions = 0, correct = 0;
  double rate() const { return truth_regions ? double(correct) / double(truth_regions) : 0.0; }
};
DetectionRate detection_rate(const HooverResult& result, double min_size);

// Hoover et al.'s ground-truth regions are connected patches of the image
// (section 2: regions hand-labelled in the range image). A plane's readings
// can come in pieces: a floor cut in two by the object on it, a tread seen
// edge-on that grazing dropouts leave as speckle of a few pixels each. No
// region growing joins pieces that do not touch, so scoring a surface as
// one truth region counts such a plane as over-segmented or missed whatever
// the segmentation does. connected_truth splits every label of `truth`
// (width x height, row-major, 0 = no ground truth) into its 8-connected
// components (8: the grid neighbours region growing uses, segment.hpp),
// numbered from 1 in scan order; surface[k] is the original label of
// component k (surface[0] = 0) and sizes[k] its pixel count.
// Throws std::invalid_argument when truth.size() != width * height.
struct ConnectedTruth {
  std::vector<int> labels;
  std::vector<int> surface;
  std::vector<std::size_t> sizes;
};
ConnectedTruth connected_truth(const std::vector<int>& truth, int width, int height);

// A machine label grid of `size` pixels: the points of regions[N - 1] get
// N, all others 0. Throws std::invalid_argument for an index outside the grid.
std::vector<int> region_label_image(const std::vector<Region>& regions, std::size_t size);

}  // namespace plocrl
